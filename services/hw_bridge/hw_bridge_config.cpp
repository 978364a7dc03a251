#include "services/hw_bridge/hw_bridge_config.hpp"

#include <cmath>

#include "common/config/yaml_config.hpp"

namespace tvmpc::hw {

namespace {

std::array<double, kNumLegs> PerLeg(const config::Node& node, const std::string& key) {
  const Eigen::VectorXd v = node.GetVector(key, kNumLegs);
  return {v[0], v[1], v[2], v[3]};
}

JointTypeVector PerJointType(const config::Node& node, const std::string& key) {
  return node.GetVector(key, 3);
}

void CheckSigns(const config::Node& node, const std::string& key,
                const std::array<double, kNumLegs>& v) {
  for (double s : v) node.Check(s == 1.0 || s == -1.0, key, "four values, each +1 or -1");
}

}  // namespace

HwBridgeConfig LoadHwBridgeConfig(const std::string& path, const std::vector<std::string>& sets) {
  HwBridgeConfig cfg;
  const config::Node root = config::Node::LoadFile(path, sets);
  cfg.rate_hz = root.Get<double>("rate_hz");
  root.Check(cfg.rate_hz >= 50.0 && cfg.rate_hz <= 2000.0, "rate_hz", "a rate in [50, 2000] Hz");
  cfg.dry_run = root.Get<bool>("dry_run");
  cfg.shutdown_damping_s = root.Get<double>("shutdown_damping_s");
  root.Check(cfg.shutdown_damping_s >= 0.0 && cfg.shutdown_damping_s <= 10.0, "shutdown_damping_s",
             "a duration in [0, 10] s");

  const config::Node spine = root.Child("spine");
  cfg.spine.transport = spine.GetEnum<SpineTransportKind>(
      "transport", {{"spidev", SpineTransportKind::kSpidev},
                    {"emulator-socket", SpineTransportKind::kEmulatorSocket}});
  const std::vector<std::string> devices = spine.GetStringList("devices");
  spine.Check(devices.size() == kNumBoards, "devices",
              "two device paths (board 0: FR+FL, board 1: HR+HL)");
  cfg.spine.devices = {devices[0], devices[1]};
  cfg.spine.speed_hz = spine.Get<int>("speed_hz");
  spine.Check(cfg.spine.speed_hz > 0 && cfg.spine.speed_hz <= 20000000, "speed_hz",
              "a clock in (0, 20e6] Hz");
  cfg.spine.emulator_timeout_ms = spine.Get<int>("emulator_timeout_ms");
  spine.Check(cfg.spine.emulator_timeout_ms >= 1, "emulator_timeout_ms", "at least 1 ms");

  const config::Node conv = root.Child("conventions");
  cfg.conventions.abad_sign = PerLeg(conv, "abad_sign");
  CheckSigns(conv, "abad_sign", cfg.conventions.abad_sign);
  cfg.conventions.hip_sign = PerLeg(conv, "hip_sign");
  CheckSigns(conv, "hip_sign", cfg.conventions.hip_sign);
  cfg.conventions.hip_offset_rad = PerLeg(conv, "hip_offset_rad");
  cfg.conventions.knee_scale = PerLeg(conv, "knee_scale");
  for (double s : cfg.conventions.knee_scale) {
    conv.Check(std::abs(s) > 0.1 && std::abs(s) <= 10.0, "knee_scale",
               "four non-zero ratios with |s| in (0.1, 10]");
  }
  cfg.conventions.knee_offset_rad = PerLeg(conv, "knee_offset_rad");
  cfg.conventions.torque_limit_nm = PerJointType(conv, "torque_limit_nm");
  conv.Check((cfg.conventions.torque_limit_nm.array() > 0.0).all(), "torque_limit_nm",
             "three positive torques");

  const config::Node imu = root.Child("imu");
  cfg.imu.device = imu.Get<std::string>("device");
  cfg.imu.baud = imu.Get<int>("baud");
  cfg.imu.timeout_s = imu.Get<double>("timeout_s");
  imu.Check(cfg.imu.timeout_s > 0.0, "timeout_s", "a positive duration");
  cfg.imu.quaternion_direction = imu.GetEnum<QuaternionDirection>(
      "quaternion_direction", {{"sensor_to_ned", QuaternionDirection::kSensorToNed},
                               {"ned_to_sensor", QuaternionDirection::kNedToSensor}});
  const Eigen::VectorXd r = imu.GetVector("R_body_sensor", 9);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) cfg.imu.R_body_sensor(i, j) = r[3 * i + j];
  }
  const Eigen::Matrix3d& R = cfg.imu.R_body_sensor;
  imu.Check(
      (R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0,
      "R_body_sensor", "a rotation matrix (9 numbers, row-major, orthonormal, det +1)");
  cfg.imu.gravity_m_s2 = imu.Get<double>("gravity_m_s2");
  imu.Check(cfg.imu.gravity_m_s2 > 9.0 && cfg.imu.gravity_m_s2 < 10.5, "gravity_m_s2",
            "standard gravity, ~9.81");

  const config::Node safety = root.Child("safety");
  SafetyConfig& s = cfg.safety;
  s.cmd_timeout_s = safety.Get<double>("cmd_timeout_s");
  safety.Check(s.cmd_timeout_s > 0.0 && s.cmd_timeout_s <= 1.0, "cmd_timeout_s",
               "a deadline in (0, 1] s");
  s.enable_ramp_s = safety.Get<double>("enable_ramp_s");
  safety.Check(s.enable_ramp_s >= 0.0 && s.enable_ramp_s <= 10.0, "enable_ramp_s",
               "a duration in [0, 10] s");
  s.enable_on_start = safety.Get<bool>("enable_on_start");
  s.damping_kd = PerJointType(safety, "damping_kd");
  s.kp_max = PerJointType(safety, "kp_max");
  s.kd_max = PerJointType(safety, "kd_max");
  safety.Check(
      (s.damping_kd.array() >= 0.0).all() && (s.damping_kd.array() <= s.kd_max.array()).all(),
      "damping_kd", "three gains in [0, kd_max]");
  s.q_min_rad = PerJointType(safety, "q_min_rad");
  s.q_max_rad = PerJointType(safety, "q_max_rad");
  safety.Check((s.q_min_rad.array() < s.q_max_rad.array()).all(), "q_max_rad",
               "limits above q_min_rad");
  s.qd_max_rad_s = PerJointType(safety, "qd_max_rad_s");
  s.max_link_failures = safety.Get<int>("max_link_failures");
  safety.Check(s.max_link_failures >= 1, "max_link_failures", "at least 1");
  s.torque_limit_nm = cfg.conventions.torque_limit_nm;
  s.dry_run = cfg.dry_run;

  root.Finish();
  return cfg;
}

}  // namespace tvmpc::hw
