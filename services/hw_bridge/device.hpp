#pragma once
// Lifecycle shared by the hardware devices (SPIne boards, IMU): unconfigured -> (Configure)
// inactive -> (Activate) active -> (Deactivate) inactive. Configure/Activate are setup steps and
// throw std::runtime_error naming the device path on failure; Deactivate never throws. The devices'
// Read/Write are loop calls: they return a DeviceStatus, never throw, and return kNotActive unless
// active.
namespace tvmpc::hw {

enum class LifecycleState { kUnconfigured, kInactive, kActive };

enum class DeviceStatus {
  kOk,         // fresh data read / command written
  kNoNewData,  // nothing new this tick (e.g. the IMU had no complete packet); previous data still
               // valid
  kStale,      // no fresh data for longer than the device's timeout
  kError,      // transfer failed or data corrupt (see the device's counters)
  kNotActive,  // called outside the active state
};

const char* DeviceStatusName(DeviceStatus status);

class Device {
 public:
  virtual ~Device() = default;
  LifecycleState state() const { return state_; }
  void Configure();   // unconfigured -> inactive (opens the device)
  void Activate();    // inactive -> active
  void Deactivate();  // active -> inactive (no throw; makes the device safe, e.g. motors off)

 protected:
  virtual void OnConfigure() = 0;
  virtual void OnActivate() = 0;
  virtual void OnDeactivate() noexcept = 0;

 private:
  LifecycleState state_ = LifecycleState::kUnconfigured;
};

}  // namespace tvmpc::hw
