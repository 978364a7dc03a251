#include "services/hw_bridge/safety_layer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tvmpc::hw {

const char* SafetyModeName(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::kDisabled:
      return "disabled";
    case SafetyMode::kEnabling:
      return "enabling";
    case SafetyMode::kActive:
      return "active";
    case SafetyMode::kDamping:
      return "damping";
  }
  return "invalid";
}

bool IsCommandValid(const SafetyConfig& c, const LowCommand& command) {
  for (int i = 0; i < kNumJoints; ++i) {
    const MotorCommand& m = command.motors[static_cast<size_t>(i)];
    const int j = i % 3;
    if (!std::isfinite(m.q) || !std::isfinite(m.dq) || !std::isfinite(m.kp) ||
        !std::isfinite(m.kd) || !std::isfinite(m.tau)) {
      return false;
    }
    if (m.kd < 0.0 || m.kd > c.kd_max[j]) return false;
    if (m.mode == static_cast<uint8_t>(MotorCommandMode::kDamping)) continue;  // only kd is used
    if (m.mode != static_cast<uint8_t>(MotorCommandMode::kPd)) return false;
    if (m.kp < 0.0 || m.kp > c.kp_max[j]) return false;
    if (std::abs(m.tau) > c.torque_limit_nm[j]) return false;
    if (std::abs(m.dq) > c.qd_max_rad_s[j]) return false;
    if (m.kp > 0.0 && (m.q < c.q_min_rad[j] || m.q > c.q_max_rad[j])) return false;
  }
  return true;
}

SafetyLayer::SafetyLayer(const SafetyConfig& config) : config_(config) {
  for (int j = 0; j < 3; ++j) {
    if (!(config.q_min_rad[j] < config.q_max_rad[j])) {
      throw std::invalid_argument(
          "safety: soft limit q_min_rad must be below q_max_rad for joint type " +
          std::to_string(j));
    }
    if (config.damping_kd[j] < 0.0 || config.damping_kd[j] > config.kd_max[j]) {
      throw std::invalid_argument("safety: damping_kd must be within [0, kd_max] for joint type " +
                                  std::to_string(j));
    }
  }
  if (!(config.cmd_timeout_s > 0.0) || config.enable_ramp_s < 0.0 || config.max_link_failures < 1) {
    throw std::invalid_argument(
        "safety: cmd_timeout_s > 0, enable_ramp_s >= 0, max_link_failures >= 1 expected");
  }
}

bool SafetyLayer::InsideSoftLimits(const JointMeasurements& m) const {
  for (int i = 0; i < kNumJoints; ++i) {
    const int j = i % 3;
    if (m.q[i] < config_.q_min_rad[j] || m.q[i] > config_.q_max_rad[j]) return false;
  }
  return true;
}

bool SafetyLayer::CausesCleared(const SafetyInputs& in) const {
  return !in.estop_engaged && !in.shutdown_request && have_valid_ &&
         in.now_s - last_valid_s_ <= config_.cmd_timeout_s && InsideSoftLimits(*in.measured) &&
         in.max_consecutive_link_failures < static_cast<uint64_t>(config_.max_link_failures);
}

void SafetyLayer::Step(const SafetyInputs& in, SafetyOutputs* out) {
  uint32_t raised = 0;
  const bool enabled = mode_ == SafetyMode::kEnabling || mode_ == SafetyMode::kActive;

  // 1. The new command, if any: accepted or rejected (never both used and faulted).
  if (in.command != nullptr) {
    if (!in.command->checksum_ok) {
      raised |= fault::kBadChecksum;
      ++counters_.commands_rejected;
    } else if (!IsCommandValid(config_, *in.command)) {
      raised |= fault::kInvalidCommand;
      ++counters_.commands_rejected;
    } else {
      last_valid_ = *in.command;
      last_valid_s_ = in.command_received_s;
      have_valid_ = true;
      ++counters_.commands_accepted;
    }
  }
  // 2. Watchdog and the other fault sources.
  if (enabled && in.now_s - last_valid_s_ > config_.cmd_timeout_s) {
    if ((faults_ & fault::kCmdTimeout) == 0) ++counters_.watchdog_trips;
    raised |= fault::kCmdTimeout;
  }
  if (in.estop_engaged) raised |= fault::kEstop;
  if (in.shutdown_request) raised |= fault::kShutdown;
  if (enabled && !InsideSoftLimits(*in.measured)) raised |= fault::kSoftLimit;
  if (in.max_consecutive_link_failures >= static_cast<uint64_t>(config_.max_link_failures)) {
    raised |= fault::kMotorLink;
  }
  out->new_faults = raised & ~faults_;
  faults_ |= raised;

  // 3. Mode transitions.
  if (faults_ != 0 && enabled) mode_ = SafetyMode::kDamping;
  const bool auto_enable =
      config_.enable_on_start && !ever_enabled_ && in.command != nullptr && faults_ == 0;
  if ((in.enable_request || auto_enable) && mode_ != SafetyMode::kEnabling &&
      mode_ != SafetyMode::kActive) {
    if (!config_.dry_run && CausesCleared(in)) {
      faults_ = 0;
      mode_ = SafetyMode::kEnabling;
      enable_start_s_ = in.now_s;
      ever_enabled_ = true;
    } else if (in.enable_request) {
      ++counters_.enable_requests_refused;
    }
  }
  if (mode_ == SafetyMode::kEnabling &&
      (config_.enable_ramp_s <= 0.0 || in.now_s - enable_start_s_ >= config_.enable_ramp_s)) {
    mode_ = SafetyMode::kActive;
  }
  if (config_.dry_run) mode_ = SafetyMode::kDisabled;

  out->mode = mode_;
  out->faults = faults_;
  FillOutput(in, out);
}

void SafetyLayer::FillOutput(const SafetyInputs& in, SafetyOutputs* out) const {
  JointCommands& c = out->commands;
  c.q_des.setZero();
  c.qd_des.setZero();
  c.kp.setZero();
  c.kd.setZero();
  c.tau_ff.setZero();
  const bool on = mode_ != SafetyMode::kDisabled;
  c.leg_enabled.fill(on);
  if (!on) return;
  if (mode_ == SafetyMode::kDamping) {
    for (int i = 0; i < kNumJoints; ++i) {
      c.q_des[i] = in.measured->q[i];
      c.kd[i] = config_.damping_kd[i % 3];
    }
    return;
  }
  const double alpha =
      mode_ == SafetyMode::kActive
          ? 1.0
          : std::clamp((in.now_s - enable_start_s_) / config_.enable_ramp_s, 0.0, 1.0);
  for (int i = 0; i < kNumJoints; ++i) {
    const MotorCommand& m = last_valid_.motors[static_cast<size_t>(i)];
    const double damping = (1.0 - alpha) * config_.damping_kd[i % 3];
    if (m.mode == static_cast<uint8_t>(MotorCommandMode::kDamping)) {
      c.q_des[i] = in.measured->q[i];
      c.kd[i] = alpha * m.kd + damping;
      continue;
    }
    c.q_des[i] = m.q;
    c.qd_des[i] = m.dq;
    c.kp[i] = alpha * m.kp;
    c.kd[i] = alpha * m.kd + damping;
    c.tau_ff[i] = alpha * m.tau;
  }
}

}  // namespace tvmpc::hw
