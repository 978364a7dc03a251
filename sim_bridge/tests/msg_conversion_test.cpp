// Core structs <-> DDS messages: every field lands where the IDL says.
#include <gtest/gtest.h>

#include "sim_bridge/msg_conversion.hpp"

namespace tvmpc::sim {
namespace {

TEST(MsgConversion, LowCmdFieldsAndLowStateFields) {
  msg::LowCmd cmd{};
  cmd.tick = 42;
  for (int j = 0; j < kNumJoints; ++j) {
    cmd.motors[j] = msg::MotorCmd{static_cast<uint8_t>(j % 2), 0.1 * j, 0.2 * j, 1.0 * j, 0.5 * j, -0.3 * j};
  }
  LowCmdInput in;
  FromMsg(cmd, &in);
  EXPECT_EQ(in.tick, 42u);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(in.joints[j].mode, j % 2);
    EXPECT_EQ(in.joints[j].q, 0.1 * j);
    EXPECT_EQ(in.joints[j].dq, 0.2 * j);
    EXPECT_EQ(in.joints[j].kp, 1.0 * j);
    EXPECT_EQ(in.joints[j].kd, 0.5 * j);
    EXPECT_EQ(in.joints[j].tau, -0.3 * j);
  }
  LowStateOutput s;
  for (int j = 0; j < kNumJoints; ++j) {
    s.q[j] = j;
    s.dq[j] = 10 + j;
    s.tau_est[j] = 20 + j;
  }
  s.imu_quaternion_wxyz = {0.5, 0.6, 0.7, 0.8};
  s.gyro_rad_s = {1, 2, 3};
  s.accel_m_s2 = {4, 5, 6};
  msg::LowState m{};
  ToMsg(s, 7, 14'000'000, msg::kLowStateSimulated, &m);
  EXPECT_EQ(m.tick, 7u);
  EXPECT_EQ(m.stamp_ns, 14'000'000u);
  EXPECT_EQ(m.status_flags, msg::kLowStateSimulated);
  EXPECT_EQ(m.motors[11].q, 11);
  EXPECT_EQ(m.motors[11].dq, 21);
  EXPECT_EQ(m.motors[11].tau_est, 31);
  EXPECT_EQ(m.imu.quaternion[0], 0.5);
  EXPECT_EQ(m.imu.quaternion[3], 0.8);
  EXPECT_EQ(m.imu.gyroscope[2], 3);
  EXPECT_EQ(m.imu.accelerometer[0], 4);
}

TEST(MsgConversion, GroundTruthLayout) {
  GroundTruthOutput g;
  g.sim_time_s = 1.5;
  g.position_W = Eigen::Vector3d(1, 2, 3);
  g.quaternion_WB = Eigen::Quaterniond(0.1, 0.2, 0.3, 0.4);
  g.velocity_W = Eigen::Vector3d(4, 5, 6);
  g.omega_W = Eigen::Vector3d(7, 8, 9);
  for (int leg = 0; leg < 4; ++leg) {
    g.foot_position_W[leg] = Eigen::Vector3d(leg, 10 + leg, 20 + leg);
    g.foot_force_W[leg] = Eigen::Vector3d(-leg, -10 - leg, -20 - leg);
    g.foot_contact[leg] = leg % 2 == 1;
  }
  g.kinetic_energy_j = 11;
  g.potential_energy_j = 12;
  for (int j = 0; j < kNumJoints; ++j) {
    g.q[j] = j;
    g.dq[j] = -j;
  }
  msg::GroundTruth m{};
  ToMsg(g, 9, 18, &m);
  EXPECT_EQ(m.tick, 9u);
  EXPECT_EQ(m.stamp_ns, 18u);
  EXPECT_EQ(m.sim_time_s, 1.5);
  EXPECT_EQ(m.position[2], 3);
  EXPECT_EQ(m.quaternion[0], 0.1);
  EXPECT_EQ(m.quaternion[1], 0.2);
  EXPECT_EQ(m.quaternion[3], 0.4);
  EXPECT_EQ(m.velocity_world[1], 5);
  EXPECT_EQ(m.omega_world[2], 9);
  EXPECT_EQ(m.foot_position_world[3 * 2 + 1], 12);  // HR y
  EXPECT_EQ(m.contact_force_world[3 * 3 + 2], -23);  // HL z
  EXPECT_EQ(m.contact[0], 0);
  EXPECT_EQ(m.contact[1], 1);
  EXPECT_EQ(m.kinetic_energy, 11);
  EXPECT_EQ(m.potential_energy, 12);
  EXPECT_EQ(m.q[5], 5);
  EXPECT_EQ(m.dq[5], -5);
}

}  // namespace
}  // namespace tvmpc::sim
