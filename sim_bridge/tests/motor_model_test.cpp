// Motor driver law, torque/back-EMF limits, joint friction and command validation.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "sim_bridge/motor_model.hpp"

namespace tvmpc::sim {
namespace {

JointCommand Pd(double q, double dq, double kp, double kd, double tau) {
  return JointCommand{static_cast<uint8_t>(JointMode::kPd), q, dq, kp, kd, tau};
}

TEST(MotorModel, PdLawAndDampingMode) {
  MotorParams p;
  EXPECT_NEAR(MotorTorque(Pd(0.5, 0.0, 10.0, 1.0, 0.3), false, 0.2, 0.0, 0, p), 10 * 0.3 + 0.3, 1e-12);
  EXPECT_NEAR(MotorTorque(Pd(0.5, 1.0, 10.0, 1.0, 0.0), false, 0.5, 0.5, 0, p), 0.5, 1e-12);
  // Forced damping ignores the command; mode 0 as well.
  EXPECT_NEAR(MotorTorque(Pd(0.5, 0.0, 10.0, 1.0, 0.3), true, 0.2, 2.0, 0, p), -p.damping_kd * 2.0, 1e-12);
  JointCommand damp = Pd(0.5, 0.0, 10.0, 1.0, 0.3);
  damp.mode = 0;
  EXPECT_NEAR(MotorTorque(damp, false, 0.2, -1.0, 0, p), p.damping_kd, 1e-12);
}

TEST(MotorModel, TorqueAndBackEmfLimits) {
  MotorParams p;  // 17 N*m, 40 rad/s on every joint
  EXPECT_EQ(ClampMotorTorque(100.0, 0.0, 0, p), 17.0);
  EXPECT_EQ(ClampMotorTorque(-100.0, 0.0, 0, p), -17.0);
  EXPECT_NEAR(ClampMotorTorque(100.0, 20.0, 0, p), 8.5, 1e-12);   // half speed: half torque
  EXPECT_NEAR(ClampMotorTorque(-100.0, -30.0, 0, p), -4.25, 1e-12);
  EXPECT_EQ(ClampMotorTorque(100.0, 45.0, 0, p), 0.0);            // beyond max speed: nothing
  EXPECT_EQ(ClampMotorTorque(-100.0, 45.0, 0, p), -17.0);         // braking keeps full torque
}

TEST(MotorModel, FrictionIsSmoothedDryPlusViscous) {
  MotorParams p;
  EXPECT_EQ(JointFrictionTorque(0.0, 0, p), 0.0);
  EXPECT_NEAR(JointFrictionTorque(10.0, 0, p), -0.1 - 0.2, 1e-6);
  EXPECT_NEAR(JointFrictionTorque(-p.coulomb_velocity_scale_rad_s, 0, p),
              0.01 * 0.1 + 0.2 * std::tanh(1.0), 1e-12);
}

TEST(MotorModel, ValidationRejectsBadCommands) {
  MotorParams p;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ValidateJointCommand(Pd(0, 0, 20, 1, 0), p), CommandCheck::kOk);
  EXPECT_EQ(ValidateJointCommand(Pd(nan, 0, 20, 1, 0), p), CommandCheck::kNonFinite);
  EXPECT_EQ(ValidateJointCommand(Pd(0, inf, 20, 1, 0), p), CommandCheck::kNonFinite);
  EXPECT_EQ(ValidateJointCommand(Pd(0, 0, -1, 1, 0), p), CommandCheck::kBadGain);
  EXPECT_EQ(ValidateJointCommand(Pd(0, 0, p.kp_max * 2, 1, 0), p), CommandCheck::kBadGain);
  EXPECT_EQ(ValidateJointCommand(Pd(0, 0, 20, -0.1, 0), p), CommandCheck::kBadGain);
  EXPECT_EQ(ValidateJointCommand(Pd(0, 0, 20, 1, 1e6), p), CommandCheck::kBadFeedForward);
  JointCommand bad_mode = Pd(0, 0, 20, 1, 0);
  bad_mode.mode = 7;
  EXPECT_EQ(ValidateJointCommand(bad_mode, p), CommandCheck::kBadMode);
}

}  // namespace
}  // namespace tvmpc::sim
