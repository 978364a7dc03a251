#pragma once
// Generalized coordinates of the floating-base quadruped (docs/model.md, "Coordinates"):
//   q (19) = [ p_W_base (3) | quaternion_WB (w, x, y, z) (4) | joint angles (12) ]
//   v (18) = [ v_W_base (3) | omega_B (3) | joint rates (12) ]
// p_W_base: trunk-frame origin in world [m]; the quaternion rotates trunk to world (R_WB);
// v_W_base: velocity of the trunk origin expressed in world [m/s]; omega_B: trunk angular
// velocity expressed in the trunk frame [rad/s]. Joints ordered FR, FL, HR, HL x (ab/ad, hip,
// knee) [rad, rad/s]. Accelerations use the same layout (a_W_base = d/dt v_W_base, d/dt omega_B).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/model/robot_model.hpp"

namespace tvmpc::model {

inline constexpr int kQBasePosition = 0;
inline constexpr int kQBaseQuaternion = 3;
inline constexpr int kQJoints = 7;
inline constexpr int kVBaseLinear = 0;
inline constexpr int kVBaseAngular = 3;
inline constexpr int kVJoints = 6;

using ConfigVector = Eigen::Matrix<double, kNq, 1>;
using VelocityVector = Eigen::Matrix<double, kNv, 1>;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;

// Status of the real-time algorithms (they never throw). On anything but kOk the outputs are
// left unspecified and must not be used.
enum class ModelStatus {
  kOk,
  kWrongSize,      // an input vector did not have the documented size
  kBadQuaternion,  // quaternion norm outside [0.9, 1.1] or non-finite
  kBadIndex,       // a leg index outside 0..3
};
const char* ToString(ModelStatus status);

// Quaternion (w, x, y, z) stored in q -> rotation trunk to world. Normalises; returns false
// (and identity) if the norm is outside [0.9, 1.1] or not finite.
bool BaseRotation(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Matrix3d* R_WB);

// The neutral configuration: trunk at `p_W_base` with identity orientation, joints `q_leg`
// on every leg.
ConfigVector NeutralConfiguration(const Eigen::Vector3d& p_W_base, const Eigen::Vector3d& q_leg);

// q_out = q (+) v*dt: position += v_W*dt, orientation composed with exp(omega_B*dt) on the right
// (exact for constant omega_B), joints += rates*dt. Output quaternion is unit. Allocation-free.
ModelStatus IntegrateConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                                   Eigen::Ref<Eigen::VectorXd> q_out);

}  // namespace tvmpc::model
