#include "services/hw_bridge/hw_bridge_core.hpp"

namespace tvmpc::hw {

HwBridgeCore::HwBridgeCore(const SafetyConfig& safety) : safety_(safety) {}

void HwBridgeCore::Step(const HwBridgeInputs& in, HwBridgeOutputs* out) {
  SafetyInputs s;
  s.now_s = in.now_s;
  s.command = in.command;
  s.command_received_s = in.command_received_s;
  s.estop_engaged = in.estop_engaged;
  s.enable_request = in.enable_request;
  s.shutdown_request = in.shutdown_request;
  s.measured = &in.joints;
  s.max_consecutive_link_failures = in.max_consecutive_link_failures;
  safety_.Step(s, &safety_out_);

  out->commands = safety_out_.commands;
  out->mode = safety_out_.mode;
  out->faults = safety_out_.faults;
  out->new_faults = safety_out_.new_faults;

  BridgeLowState& ls = out->low_state;
  ls.tick = tick_++;
  ls.stamp_ns = in.stamp_ns;
  ls.joints = in.joints;
  ls.imu = in.imu;
  const bool imu_ok = in.imu.valid && (in.imu_status == DeviceStatus::kOk ||
                                       in.imu_status == DeviceStatus::kNoNewData);
  ls.imu.valid = imu_ok;
  ls.imu_fault = !imu_ok;
  ls.cmd_timeout = (safety_out_.faults & fault::kCmdTimeout) != 0;
  ls.cmd_bad_checksum = (safety_out_.faults & fault::kBadChecksum) != 0;
  ls.estop = (safety_out_.faults & (fault::kEstop | fault::kShutdown)) != 0 || in.estop_engaged;
  ls.motor_fault =
      in.spine_status != DeviceStatus::kOk || (safety_out_.faults & fault::kMotorLink) != 0;
}

}  // namespace tvmpc::hw
