#pragma once
// Joint actuator model of the simulated Mini Cheetah: the motor drivers' PD law, the torque limits and
// the joint friction. These are evaluated continuously inside the physics (as the 40 kHz drivers do).
//
//   tau_cmd = kp (q_des - q) + kd (qd_des - qd) + tau_ff          (mode kPd)
//   tau_cmd = -kd_damping qd                                      (mode kDamping, or no/stale command)
//   tau_motor = clamp(tau_cmd) with |tau| <= tau_max, and, when tau pushes along the motion, the back-EMF
//               limit tau_max * max(0, 1 - |qd| / qd_max) (linear drop to 0 at the maximum speed);
//               braking torque (opposite to qd) keeps the full tau_max.
//   tau_friction = -b qd - tau_c tanh(qd / v_c)   (dry friction smoothed with the velocity scale v_c)
// Units: rad, rad/s, N*m. Allocation-free, never throws.
#include <array>
#include <cstdint>

#include <Eigen/Dense>

namespace tvmpc::sim {

inline constexpr int kNumJoints = 12;  // FR, FL, HR, HL x (ab/ad, hip, knee); index = 3 * leg + joint

enum class JointMode : uint8_t { kDamping = 0, kPd = 1 };  // wire values of MotorCmd_.mode

struct JointCommand {
  uint8_t mode = 0;  // raw wire value, validated by ValidateJointCommand
  double q = 0.0, dq = 0.0, kp = 0.0, kd = 0.0, tau = 0.0;
};

struct MotorParams {
  Eigen::Matrix<double, kNumJoints, 1> torque_limit_nm = Eigen::Matrix<double, kNumJoints, 1>::Constant(17.0);
  Eigen::Matrix<double, kNumJoints, 1> max_speed_rad_s = Eigen::Matrix<double, kNumJoints, 1>::Constant(40.0);
  double kp_max = 500.0;          // largest accepted stiffness [N*m/rad]
  double kd_max = 50.0;           // largest accepted damping [N*m*s/rad]
  double tau_ff_max_nm = 100.0;   // largest accepted |feed-forward| (clamped afterwards anyway) [N*m]
  double damping_kd = 1.0;        // kd of the damping mode [N*m*s/rad]
  // Joint friction per joint (the simulator fills these from the URDF <dynamics damping friction>).
  Eigen::Matrix<double, kNumJoints, 1> viscous_nm_s_rad = Eigen::Matrix<double, kNumJoints, 1>::Constant(0.01);
  Eigen::Matrix<double, kNumJoints, 1> coulomb_nm = Eigen::Matrix<double, kNumJoints, 1>::Constant(0.2);
  double coulomb_velocity_scale_rad_s = 0.1;
};

enum class CommandCheck : uint8_t { kOk = 0, kNonFinite, kBadGain, kBadMode, kBadFeedForward };

// Checks one joint command (finite numbers, 0 <= kp <= kp_max, 0 <= kd <= kd_max, known mode,
// |tau| <= tau_ff_max). Damping-mode commands only need a known mode and finite numbers.
CommandCheck ValidateJointCommand(const JointCommand& cmd, const MotorParams& p);

// Motor torque at joint `j` for the state (q, qd); `damping` forces the damping mode.
double MotorTorque(const JointCommand& cmd, bool damping, double q, double qd, int j, const MotorParams& p);

// Applies |tau| <= tau_max and the back-EMF limit of joint j.
double ClampMotorTorque(double tau, double qd, int j, const MotorParams& p);

// Friction torque of joint j (viscous + smoothed dry friction).
double JointFrictionTorque(double qd, int j, const MotorParams& p);

}  // namespace tvmpc::sim
