#include "services/hw_bridge/device.hpp"

#include <stdexcept>

namespace tvmpc::hw {

const char* DeviceStatusName(DeviceStatus status) {
  switch (status) {
    case DeviceStatus::kOk:
      return "ok";
    case DeviceStatus::kNoNewData:
      return "no_new_data";
    case DeviceStatus::kStale:
      return "stale";
    case DeviceStatus::kError:
      return "error";
    case DeviceStatus::kNotActive:
      return "not_active";
  }
  return "invalid";
}

void Device::Configure() {
  if (state_ != LifecycleState::kUnconfigured)
    throw std::logic_error("device: Configure() called twice");
  OnConfigure();
  state_ = LifecycleState::kInactive;
}

void Device::Activate() {
  if (state_ != LifecycleState::kInactive)
    throw std::logic_error("device: Activate() needs the inactive state");
  OnActivate();
  state_ = LifecycleState::kActive;
}

void Device::Deactivate() {
  if (state_ != LifecycleState::kActive) return;
  OnDeactivate();
  state_ = LifecycleState::kInactive;
}

}  // namespace tvmpc::hw
