#include "sim_bridge/tests/sim_test_util.hpp"

namespace tvmpc::sim::testing {

std::string SourcePath(const std::string& relative) { return std::string(TVMPC_SOURCE_DIR) + "/" + relative; }

SimConfig TestConfig() {
  SimConfig c = LoadSimConfig(SourcePath("configs/sim_bridge.yaml"));
  c.imu.gyro_noise_std_rad_s = 0.0;
  c.imu.accel_noise_std_m_s2 = 0.0;
  c.imu.orientation_noise_std_rad = 0.0;
  c.encoders.q_noise_std_rad = 0.0;
  c.encoders.dq_noise_std_rad_s = 0.0;
  return c;
}

LowCmdInput HoldCommand(const Eigen::Vector3d& leg_q, double kp, double kd) {
  LowCmdInput cmd;
  for (int j = 0; j < kNumJoints; ++j) {
    cmd.joints[j].mode = static_cast<uint8_t>(JointMode::kPd);
    cmd.joints[j].q = leg_q[j % 3];
    cmd.joints[j].kp = kp;
    cmd.joints[j].kd = kd;
  }
  return cmd;
}

}  // namespace tvmpc::sim::testing
