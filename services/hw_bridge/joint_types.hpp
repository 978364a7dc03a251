#pragma once
// Robot-side joint quantities exchanged between the bridge core, the safety layer and the SPIne
// driver. Leg order FR, FL, HR, HL; joint order ab/ad, hip, knee; index = 3 * leg + joint. SI
// units, robot conventions (q = 0 is the leg straight down, as in the URDF and the simulator).
#include <array>

#include <Eigen/Core>

namespace tvmpc::hw {

constexpr int kNumLegs = 4;
constexpr int kNumJoints = 12;
constexpr int kNumBoards = 2;  // SPIne board 0 serves FR, FL; board 1 serves HR, HL
constexpr int kLegsPerBoard = 2;

using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
using JointTypeVector = Eigen::Vector3d;  // one value per joint type: ab/ad, hip, knee

// What the motor drivers are told: τ = kp (q_des − q) + kd (qd_des − qd) + tau_ff on each joint of
// an enabled leg; a disabled leg produces no torque (board flags off).
struct JointCommands {
  JointVector q_des = JointVector::Zero();   // [rad]
  JointVector qd_des = JointVector::Zero();  // [rad/s]
  JointVector kp = JointVector::Zero();      // [N·m/rad]
  JointVector kd = JointVector::Zero();      // [N·m·s/rad]
  JointVector tau_ff = JointVector::Zero();  // [N·m]
  std::array<bool, kNumLegs> leg_enabled{};  // board enable flag per leg
};

// What the boards reported in the last exchange.
struct JointMeasurements {
  JointVector q = JointVector::Zero();   // [rad]
  JointVector qd = JointVector::Zero();  // [rad/s]
  JointVector tau_est =
      JointVector::Zero();  // [N·m] the commanded PD torque (SPIne reports no torque)
  std::array<bool, kNumBoards>
      board_valid{};  // false: no reply or bad checksum in the last exchange
};

}  // namespace tvmpc::hw
