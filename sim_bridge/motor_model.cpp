#include "sim_bridge/motor_model.hpp"

#include <algorithm>
#include <cmath>

namespace tvmpc::sim {

CommandCheck ValidateJointCommand(const JointCommand& cmd, const MotorParams& p) {
  if (!std::isfinite(cmd.q) || !std::isfinite(cmd.dq) || !std::isfinite(cmd.kp) ||
      !std::isfinite(cmd.kd) || !std::isfinite(cmd.tau)) {
    return CommandCheck::kNonFinite;
  }
  if (cmd.mode == static_cast<uint8_t>(JointMode::kDamping)) return CommandCheck::kOk;
  if (cmd.mode != static_cast<uint8_t>(JointMode::kPd)) return CommandCheck::kBadMode;
  if (cmd.kp < 0.0 || cmd.kp > p.kp_max || cmd.kd < 0.0 || cmd.kd > p.kd_max) {
    return CommandCheck::kBadGain;
  }
  if (std::abs(cmd.tau) > p.tau_ff_max_nm) return CommandCheck::kBadFeedForward;
  return CommandCheck::kOk;
}

double ClampMotorTorque(double tau, double qd, int j, const MotorParams& p) {
  const double tau_max = p.torque_limit_nm[j];
  double limit = tau_max;
  if (tau * qd > 0.0) {
    limit = tau_max * std::max(0.0, 1.0 - std::abs(qd) / p.max_speed_rad_s[j]);
  }
  return std::clamp(tau, -limit, limit);
}

double MotorTorque(const JointCommand& cmd, bool damping, double q, double qd, int j,
                   const MotorParams& p) {
  double tau;
  if (damping || cmd.mode != static_cast<uint8_t>(JointMode::kPd)) {
    tau = -p.damping_kd * qd;
  } else {
    tau = cmd.kp * (cmd.q - q) + cmd.kd * (cmd.dq - qd) + cmd.tau;
  }
  return ClampMotorTorque(tau, qd, j, p);
}

double JointFrictionTorque(double qd, int j, const MotorParams& p) {
  return -p.viscous_nm_s_rad[j] * qd -
         p.coulomb_nm[j] * std::tanh(qd / p.coulomb_velocity_scale_rad_s);
}

}  // namespace tvmpc::sim
