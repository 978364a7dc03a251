#include "services/wbc/wbc_config.hpp"

#include <cmath>

#include "common/config/yaml_config.hpp"
#include "common/wbc/wbc_settings_config.hpp"

namespace tvmpc::wbc_service {
namespace {

Eigen::Vector3d Vec3(const config::Node& node, const std::string& key, double min_value) {
  const Eigen::VectorXd v = node.GetVector(key, 3);
  node.Check(v.allFinite() && (v.array() >= min_value).all(), key,
             "three finite numbers >= " + std::to_string(min_value));
  return v;
}

double Positive(const config::Node& node, const std::string& key) {
  const double value = node.Get<double>(key);
  node.Check(value > 0.0 && std::isfinite(value), key, "a positive number");
  return value;
}

JointInterpolationConfig ReadInterpolation(const config::Node& node) {
  JointInterpolationConfig c;
  c.duration_s = Positive(node, "duration_s");
  c.kp_nm_rad = Vec3(node, "kp_nm_rad", 0.0);
  c.kd_nm_s_rad = Vec3(node, "kd_nm_s_rad", 0.0);
  return c;
}

LeapFlightConfig ReadLeapFlight(const config::Node& node) {
  LeapFlightConfig c;
  c.joint_space = node.Get<bool>("joint_space");
  c.hold_fraction = node.Get<double>("hold_fraction");
  node.Check(c.hold_fraction >= 0.0 && c.hold_fraction < 1.0, "hold_fraction", "0 <= fraction < 1");
  c.settle_s = node.Get<double>("settle_s");
  node.Check(c.settle_s >= 0.0 && c.settle_s < 1.0, "settle_s", "0 <= time < 1 [s]");
  c.leg_extension_m = node.Get<double>("leg_extension_m");
  node.Check(c.leg_extension_m >= 0.0 && c.leg_extension_m < 0.1, "leg_extension_m", "0 <= length < 0.1 [m]");
  c.predict_attitude = node.Get<bool>("predict_attitude");
  c.kp_nm_rad = Vec3(node, "kp_nm_rad", 0.0);
  c.kd_nm_s_rad = Vec3(node, "kd_nm_s_rad", 0.0);
  return c;
}

}  // namespace

WbcConfig LoadWbcConfig(const std::string& path, const std::vector<std::string>& sets) {
  const auto root = config::Node::LoadFile(path, sets);
  WbcConfig c;
  c.robot_model = model::ReadRobotModelConfig(root.Child("robot_model"));
  c.rate_hz = root.Get<double>("rate_hz");
  root.Check(c.rate_hz == 500.0 || c.rate_hz == 1000.0, "rate_hz", "500 or 1000");
  c.wbc = wbc::ReadWbcSettings(root.Child("wbc"));
  const auto joint = root.Child("joint_pd");
  c.joint_kp_nm_rad = Vec3(joint, "kp_nm_rad", 0.0);
  c.joint_kd_nm_s_rad = Vec3(joint, "kd_nm_s_rad", 0.0);
  const auto poses = root.Child("poses");
  c.stand_q_rad = poses.GetVector("stand_q_rad", 3);
  c.folded_q_rad = poses.GetVector("folded_q_rad", 3);
  const auto stand_up = root.Child("stand_up");
  c.stand_up = ReadInterpolation(stand_up);
  c.stand_up.legs_along_gravity = stand_up.GetOr<bool>("legs_along_gravity", true);
  c.lie_down = ReadInterpolation(root.Child("lie_down"));
  const auto balance = root.Child("balance");
  c.balance_weight_floating_base = Positive(balance, "weight_floating_base");
  c.default_body_height_m = Positive(balance, "default_body_height_m");
  c.mu = Positive(balance, "mu");
  c.target_rate_m_s = Positive(balance, "target_rate_m_s");
  c.target_rate_rad_s = Positive(balance, "target_rate_rad_s");
  const auto swing = root.Child("swing");
  c.swing_height_m = swing.Get<double>("height_m");
  swing.Check(c.swing_height_m >= 0.0 && c.swing_height_m < 0.3, "height_m", "0 <= height < 0.3 m");
  const auto planner = root.Child("planner");
  c.planner.expected = planner.Get<bool>("expected");
  c.planner.mpc_period_ticks = planner.Get<int>("mpc_period_ticks");
  planner.Check(c.planner.mpc_period_ticks >= 1, "mpc_period_ticks", "an integer >= 1");
  c.planner.wait_timeout_s = Positive(planner, "wait_timeout_s");
  c.planner.grace_s = planner.Get<double>("grace_s");
  planner.Check(c.planner.grace_s >= 0.0, "grace_s", "a number >= 0");
  const auto safety = root.Child("safety");
  c.safety.body_state_timeout_s = Positive(safety, "body_state_timeout_s");
  c.safety.max_tilt_rad = Positive(safety, "max_tilt_rad");
  c.safety.joint_limit_margin_rad = safety.Get<double>("joint_limit_margin_rad");
  safety.Check(c.safety.joint_limit_margin_rad >= 0.0, "joint_limit_margin_rad", "a number >= 0");
  c.safety.torque_limit_nm = Vec3(safety, "torque_limit_nm", 0.0);
  c.safety.kp_max_nm_rad = Positive(safety, "kp_max_nm_rad");
  c.safety.kd_max_nm_s_rad = Positive(safety, "kd_max_nm_s_rad");
  c.safety.damping_kd_nm_s_rad = Positive(safety, "damping_kd_nm_s_rad");
  c.safety.max_foot_force_n = Positive(safety, "max_foot_force_n");
  if (root.Has("leap_flight")) c.leap_flight = ReadLeapFlight(root.Child("leap_flight"));
  root.Finish();
  return c;
}

}  // namespace tvmpc::wbc_service
