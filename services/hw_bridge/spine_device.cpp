#include "services/hw_bridge/spine_device.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tvmpc::hw {

SpineDevice::SpineDevice(const JointConventions& conventions, TransportFactory factory)
    : conventions_(conventions), factory_(std::move(factory)) {}

void SpineDevice::OnConfigure() {
  for (int b = 0; b < kNumBoards; ++b) {
    transports_[static_cast<size_t>(b)] = factory_(b);
    if (!transports_[static_cast<size_t>(b)]) {
      throw std::runtime_error("spine: no transport for board " + std::to_string(b));
    }
  }
}

void SpineDevice::OnActivate() {
  // One exchange with motors off so that Read() has real joint positions before the first command.
  JointCommands off;
  Exchange(off);
}

void SpineDevice::OnDeactivate() noexcept {
  JointCommands off;
  Exchange(off);
}

DeviceStatus SpineDevice::Read(JointMeasurements* out) const {
  if (state() != LifecycleState::kActive) return DeviceStatus::kNotActive;
  *out = measurements_;
  return (measurements_.board_valid[0] && measurements_.board_valid[1]) ? DeviceStatus::kOk
                                                                        : DeviceStatus::kError;
}

DeviceStatus SpineDevice::Write(const JointCommands& commands) {
  if (state() != LifecycleState::kActive) return DeviceStatus::kNotActive;
  return Exchange(commands);
}

DeviceStatus SpineDevice::Exchange(const JointCommands& commands) {
  bool all_ok = true;
  for (int b = 0; b < kNumBoards; ++b) {
    const auto bi = static_cast<size_t>(b);
    SpineCommand frame{};
    ToBoardCommand(conventions_, commands, b, &frame);
    SpineTransferBytes tx{};
    SpineTransferBytes rx{};
    PackSpineCommand(frame, tx.data());
    ++counters_.exchanges[bi];
    const TransferStatus status = transports_[bi]->Transfer(tx.data(), rx.data(), tx.size());
    bool ok = status == TransferStatus::kOk;
    if (!ok) {
      ++counters_.transfer_errors[bi];
    } else {
      SpineData data{};
      ok = UnpackSpineData(rx.data(), &data);
      if (ok) {
        FromBoardData(conventions_, data, b, &measurements_);
      } else {
        ++counters_.bad_checksums[bi];
      }
    }
    measurements_.board_valid[bi] = ok;
    counters_.consecutive_failures[bi] = ok ? 0 : counters_.consecutive_failures[bi] + 1;
    all_ok = all_ok && ok;
  }
  // The boards report no torque: estimate it as the PD torque the drivers apply to the measured
  // state.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * leg + j;
      const double limit = conventions_.torque_limit_nm[j];
      const double tau = commands.kp[i] * (commands.q_des[i] - measurements_.q[i]) +
                         commands.kd[i] * (commands.qd_des[i] - measurements_.qd[i]) +
                         commands.tau_ff[i];
      measurements_.tau_est[i] =
          commands.leg_enabled[static_cast<size_t>(leg)] ? std::clamp(tau, -limit, limit) : 0.0;
    }
  }
  return all_ok ? DeviceStatus::kOk : DeviceStatus::kError;
}

}  // namespace tvmpc::hw
