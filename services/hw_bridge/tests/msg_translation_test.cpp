// DDS message <-> core translation: checksum verdict, status bits, enable request parsing.
#include <gtest/gtest.h>

#include "services/hw_bridge/msg_translation.hpp"

namespace tvmpc::hw {
namespace {

TEST(MsgTranslation, LowCmdChecksumVerdictAndFields) {
  msg::LowCmd cmd{};
  cmd.tick = 42;
  cmd.motors[7] = {1, 0.5, -0.25, 30.0, 1.5, -2.0};
  msg::SetChecksum(&cmd);
  LowCommand c = FromMsg(cmd);
  EXPECT_TRUE(c.checksum_ok);
  EXPECT_EQ(c.tick, 42U);
  EXPECT_EQ(c.motors[7].q, 0.5);
  EXPECT_EQ(c.motors[7].kd, 1.5);
  EXPECT_EQ(c.motors[7].tau, -2.0);
  cmd.motors[7].kp = 31.0;  // changed after the checksum
  EXPECT_FALSE(FromMsg(cmd).checksum_ok);
}

TEST(MsgTranslation, LowStateBitsAndValues) {
  BridgeLowState s;
  s.tick = 9;
  s.joints.q[11] = 1.25;
  s.joints.tau_est[0] = -3.0;
  s.imu.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  s.imu.accel_B = Eigen::Vector3d(0.0, 0.0, 9.8);
  s.cmd_timeout = true;
  s.imu_fault = true;
  msg::LowState m{};
  ToMsg(s, &m);
  EXPECT_EQ(m.tick, 9U);
  EXPECT_EQ(m.motors[11].q, 1.25);
  EXPECT_EQ(m.motors[0].tau_est, -3.0);
  EXPECT_NEAR(m.imu.quaternion[0], std::cos(0.15), 1e-12);
  EXPECT_NEAR(m.imu.quaternion[3], std::sin(0.15), 1e-12);
  EXPECT_EQ(m.imu.accelerometer[2], 9.8);
  EXPECT_EQ(m.status_flags, msg::kLowStateCmdTimeout | msg::kLowStateImuFault);
  s = BridgeLowState{};
  s.estop = s.motor_fault = s.cmd_bad_checksum = true;
  ToMsg(s, &m);
  EXPECT_EQ(m.status_flags,
            msg::kLowStateEstop | msg::kLowStateMotorFault | msg::kLowStateCmdBadChecksum);
}

TEST(MsgTranslation, EnableRequestNeedsReleasedStopAndExactReason) {
  msg::Estop e{};
  msg::CopyBounded("enable", e.reason);
  EXPECT_TRUE(IsEnableRequest(e));
  e.engaged = 1;
  EXPECT_FALSE(IsEnableRequest(e));
  e.engaged = 0;
  msg::CopyBounded("enabled", e.reason);
  EXPECT_FALSE(IsEnableRequest(e));
  msg::CopyBounded("", e.reason);
  EXPECT_FALSE(IsEnableRequest(e));
}

}  // namespace
}  // namespace tvmpc::hw
