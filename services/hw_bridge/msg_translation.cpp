#include "services/hw_bridge/msg_translation.hpp"

#include <cstring>

namespace tvmpc::hw {

LowCommand FromMsg(const msg::LowCmd& cmd) {
  LowCommand out;
  out.tick = cmd.tick;
  out.stamp_ns = cmd.stamp_ns;
  for (int i = 0; i < kNumJoints; ++i) {
    const msg::MotorCmd& m = cmd.motors[i];
    out.motors[static_cast<size_t>(i)] = {m.mode, m.q, m.dq, m.kp, m.kd, m.tau};
  }
  out.checksum_ok = msg::VerifyChecksum(cmd);
  return out;
}

void ToMsg(const BridgeLowState& state, msg::LowState* out) {
  out->tick = state.tick;
  out->stamp_ns = state.stamp_ns;
  for (int i = 0; i < kNumJoints; ++i) {
    out->motors[i].q = state.joints.q[i];
    out->motors[i].dq = state.joints.qd[i];
    out->motors[i].tau_est = state.joints.tau_est[i];
  }
  const Eigen::Quaterniond& q = state.imu.q_WB;
  out->imu.quaternion[0] = q.w();
  out->imu.quaternion[1] = q.x();
  out->imu.quaternion[2] = q.y();
  out->imu.quaternion[3] = q.z();
  for (int k = 0; k < 3; ++k) {
    out->imu.gyroscope[k] = state.imu.omega_B[k];
    out->imu.accelerometer[k] = state.imu.accel_B[k];
  }
  uint32_t flags = 0;
  if (state.cmd_timeout) flags |= msg::kLowStateCmdTimeout;
  if (state.cmd_bad_checksum) flags |= msg::kLowStateCmdBadChecksum;
  if (state.estop) flags |= msg::kLowStateEstop;
  if (state.imu_fault) flags |= msg::kLowStateImuFault;
  if (state.motor_fault) flags |= msg::kLowStateMotorFault;
  out->status_flags = flags;
}

bool IsEnableRequest(const msg::Estop& estop) {
  return estop.engaged == 0 &&
         std::strncmp(estop.reason, kEstopEnableReason, sizeof(estop.reason)) == 0;
}

}  // namespace tvmpc::hw
