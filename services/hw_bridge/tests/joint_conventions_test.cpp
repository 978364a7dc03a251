// Robot <-> board conventions: hand-computed values, round trips for every leg, PD-law equivalence.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "services/hw_bridge/joint_conventions.hpp"

namespace tvmpc::hw {
namespace {

constexpr double kPi = 3.14159265358979323846;

JointCommands RandomCommands(std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  JointCommands c;
  for (int i = 0; i < kNumJoints; ++i) {
    c.q_des[i] = 2.0 * u(*rng);
    c.qd_des[i] = 10.0 * u(*rng);
    c.kp[i] = 50.0 + 40.0 * u(*rng);
    c.kd[i] = 2.0 + u(*rng);
    c.tau_ff[i] = 10.0 * u(*rng);
  }
  c.leg_enabled = {true, false, false, true};
  return c;
}

TEST(JointConventions, HandComputedFrontRight) {
  const JointConventions conv;
  JointCommands c;
  c.q_des.segment<3>(0) << 0.1, 0.3, 1.6;
  c.tau_ff.segment<3>(0) << 2.0, -3.0, 10.0;
  c.kp.segment<3>(0) << 20.0, 20.0, 20.0;
  c.leg_enabled[0] = true;
  SpineCommand frame{};
  ToBoardCommand(conv, c, 0, &frame);
  EXPECT_NEAR(frame.q_des_abad[0], -0.1, 1e-6);                  // sign −1
  EXPECT_NEAR(frame.q_des_hip[0], -0.3 + kPi / 2.0, 1e-6);       // sign −1, offset +π/2
  EXPECT_NEAR(frame.q_des_knee[0], 1.6 / -0.6429 + 4.35, 1e-5);  // scale −0.6429, offset 4.35
  EXPECT_NEAR(frame.tau_abad_ff[0], -2.0, 1e-6);
  EXPECT_NEAR(frame.tau_hip_ff[0], 3.0, 1e-6);
  EXPECT_NEAR(frame.tau_knee_ff[0], 10.0 * -0.6429, 1e-5);
  EXPECT_NEAR(frame.kp_knee[0], 20.0 * 0.6429 * 0.6429, 1e-4);
  EXPECT_EQ(frame.flags[0], kSpineFlagEnable);
  EXPECT_EQ(frame.flags[1], 0);  // FL not enabled
}

TEST(JointConventions, TorqueFeedForwardIsClampedToLimits) {
  const JointConventions conv;
  JointCommands c;
  c.tau_ff[3 * 2 + 2] = 100.0;  // HR knee
  c.tau_ff[3 * 3 + 0] = -50.0;  // HL ab/ad
  SpineCommand frame{};
  ToBoardCommand(conv, c, 1, &frame);
  EXPECT_NEAR(frame.tau_knee_ff[0], 26.0 * -0.6429, 1e-4);
  EXPECT_NEAR(frame.tau_abad_ff[1], -17.0 * 1.0, 1e-5);
}

TEST(JointConventions, RoundTripEveryLeg) {
  const JointConventions conv;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const JointCommands c = RandomCommands(&rng);
    JointCommands back;
    for (int b = 0; b < kNumBoards; ++b) {
      SpineCommand frame{};
      ToBoardCommand(conv, c, b, &frame);
      FromBoardCommand(conv, frame, b, &back);
    }
    for (int i = 0; i < kNumJoints; ++i) {
      EXPECT_NEAR(back.q_des[i], c.q_des[i], 2e-6 * (1 + std::abs(c.q_des[i]) + 5))
          << "joint " << i;
      EXPECT_NEAR(back.qd_des[i], c.qd_des[i], 1e-5) << "joint " << i;
      EXPECT_NEAR(back.kp[i], c.kp[i], 1e-4) << "joint " << i;
      EXPECT_NEAR(back.kd[i], c.kd[i], 1e-5) << "joint " << i;
      EXPECT_NEAR(back.tau_ff[i], c.tau_ff[i], 1e-5) << "joint " << i;
    }
    EXPECT_EQ(back.leg_enabled, c.leg_enabled);

    JointMeasurements m;
    for (int i = 0; i < kNumJoints; ++i) {
      m.q[i] = c.q_des[i];
      m.qd[i] = c.qd_des[i];
    }
    JointMeasurements m_back;
    for (int b = 0; b < kNumBoards; ++b) {
      SpineData data{};
      ToBoardData(conv, m, b, &data);
      FromBoardData(conv, data, b, &m_back);
    }
    EXPECT_LT((m_back.q - m.q).cwiseAbs().maxCoeff(), 1e-5);
    EXPECT_LT((m_back.qd - m.qd).cwiseAbs().maxCoeff(), 1e-5);
  }
}

// The board's PD law in board units, mapped back to the robot side, equals the robot-side PD law.
TEST(JointConventions, BoardPdEqualsRobotPd) {
  const JointConventions conv;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const JointCommands c = RandomCommands(&rng);
  JointMeasurements m;
  for (int i = 0; i < kNumJoints; ++i) {
    m.q[i] = c.q_des[i] + 0.2 * u(rng);
    m.qd[i] = c.qd_des[i] + u(rng);
  }
  for (int b = 0; b < kNumBoards; ++b) {
    SpineCommand cf{};
    SpineData df{};
    ToBoardCommand(conv, c, b, &cf);
    ToBoardData(conv, m, b, &df);
    const float* qb[3] = {df.q_abad, df.q_hip, df.q_knee};
    const float* qdb[3] = {df.qd_abad, df.qd_hip, df.qd_knee};
    const float* q_des[3] = {cf.q_des_abad, cf.q_des_hip, cf.q_des_knee};
    const float* qd_des[3] = {cf.qd_des_abad, cf.qd_des_hip, cf.qd_des_knee};
    const float* kp[3] = {cf.kp_abad, cf.kp_hip, cf.kp_knee};
    const float* kd[3] = {cf.kd_abad, cf.kd_hip, cf.kd_knee};
    const float* tau[3] = {cf.tau_abad_ff, cf.tau_hip_ff, cf.tau_knee_ff};
    for (int slot = 0; slot < 2; ++slot) {
      const int leg = 2 * b + slot;
      for (int j = 0; j < 3; ++j) {
        const int i = 3 * leg + j;
        const double tau_board = kp[j][slot] * (q_des[j][slot] - qb[j][slot]) +
                                 kd[j][slot] * (qd_des[j][slot] - qdb[j][slot]) + tau[j][slot];
        const double tau_robot =
            c.kp[i] * (c.q_des[i] - m.q[i]) + c.kd[i] * (c.qd_des[i] - m.qd[i]) + c.tau_ff[i];
        EXPECT_NEAR(tau_board / conv.Scale(leg, j), tau_robot, 1e-3 * (1.0 + std::abs(tau_robot)))
            << "leg " << leg << " joint " << j;
      }
    }
  }
}

}  // namespace
}  // namespace tvmpc::hw
