#pragma once
// Inputs, outputs and settings of the whole-body controller (KinWBC + WBIC, docs/wbc.md).
// Frames: W world (z up), B trunk. Coordinates of q/v/a as in common/model/coordinates.hpp
// (v = [v_W_base, omega_B, joint rates]). Units SI. Plain fixed-size data: copying never allocates.
#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/model/coordinates.hpp"
#include "common/model/robot_model.hpp"

namespace tvmpc::wbc {

inline constexpr int kNumLegs = model::kNumLegs;
inline constexpr int kNumJoints = model::kNumJoints;
inline constexpr int kNv = model::kNv;
inline constexpr int kNq = model::kNq;
inline constexpr int kMaxContactRows = 3 * kNumLegs;  // 12

using Vector12d = Eigen::Matrix<double, kNumJoints, 1>;
using LegVectors = std::array<Eigen::Vector3d, kNumLegs>;

// Four zero vectors (Eigen's default constructor leaves values uninitialised).
inline LegVectors ZeroLegVectors() {
  LegVectors v;
  for (auto& x : v) x.setZero();
  return v;
}

// Proportional/derivative gains of one 3-D task, per axis (task coordinates).
struct TaskGains {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();  // [1/s^2]
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();  // [1/s]
};

// Controller settings (configs/wbc.yaml, section `wbc`). MIT's values as defaults.
struct WbcSettings {
  TaskGains body_position{Eigen::Vector3d::Constant(100.0), Eigen::Vector3d::Constant(10.0)};
  TaskGains body_orientation{Eigen::Vector3d::Constant(100.0), Eigen::Vector3d::Constant(10.0)};
  TaskGains foot{Eigen::Vector3d::Constant(500.0), Eigen::Vector3d::Constant(10.0)};
  double weight_floating_base = 0.1;  // WBIC cost on each floating-base acceleration correction
  double weight_force = 1.0;          // WBIC cost on each reaction-force correction
  double fz_min_n = 0.0;              // plane-normal force bounds per stance foot [N]
  double fz_max_n = 150.0;
  // Relative eigenvalue threshold of the pseudo-inverses (of J J^T and J A^-1 J^T).
  double pinv_tolerance = 1e-10;
};

// What the controller should do this tick.
struct WbcCommand {
  std::array<bool, kNumLegs> stance{};  // leg in contact (contact task + friction pyramid)
  // Per-foot friction plane R_pl (columns t1, t2, n in W) and friction coefficient.
  std::array<Eigen::Matrix3d, kNumLegs> plane_rotation{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(),
                                                      Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  std::array<double, kNumLegs> mu{0.4, 0.4, 0.4, 0.4};
  // Reaction-force feed-forward per foot in W [N] (MPC plan or gravity compensation).
  LegVectors force_W = ZeroLegVectors();
  // Trunk reference: origin position/velocity/acceleration in W, orientation R_WB, angular
  // velocity and acceleration in W.
  Eigen::Vector3d body_position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_velocity_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_acceleration_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond body_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d body_omega_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d body_alpha_W = Eigen::Vector3d::Zero();
  // Swing-foot references (foot sphere centre) in W; used for legs with stance = false.
  LegVectors foot_position_W = ZeroLegVectors();
  LegVectors foot_velocity_W = ZeroLegVectors();
  LegVectors foot_acceleration_W = ZeroLegVectors();
  // WBIC floating-base weight override (<= 0: use WbcSettings::weight_floating_base), e.g.
  // 1000 in balance stand.
  double weight_floating_base = 0.0;
};

enum class WbcStatus : uint8_t {
  kOk = 0,
  kModelFailed,  // bad q/v (quaternion, size): outputs not usable
  kQpFailed,     // WBIC QP not optimal: torques = KinWBC accelerations with the commanded forces
  kNonFinite,    // NaN/inf in the command or the result
};
const char* ToString(WbcStatus status);

struct WbcOutput {
  WbcStatus status = WbcStatus::kModelFailed;
  Vector12d q_cmd = Vector12d::Zero();     // joint position targets [rad]
  Vector12d qd_cmd = Vector12d::Zero();    // joint velocity targets [rad/s]
  Vector12d tau_ff = Vector12d::Zero();    // joint feed-forward torques [N m]
  model::VelocityVector qdd = model::VelocityVector::Zero();  // WBIC accelerations (layout of v)
  LegVectors force_W = ZeroLegVectors();  // final reaction forces (zero in swing) [N]
  int qp_iterations = 0;
};

}  // namespace tvmpc::wbc
