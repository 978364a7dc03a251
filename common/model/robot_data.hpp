#pragma once
// Workspace for the algorithms in dynamics.hpp: every result and all scratch, fixed-size, so
// the algorithms never allocate. One RobotData per thread/consumer; it is plain data.
// Spatial vectors are 6-vectors (angular; linear) expressed in the body's own link frame.

#include <array>

#include <Eigen/Core>

#include "common/model/coordinates.hpp"
#include "common/model/robot_model.hpp"

namespace tvmpc::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using MassMatrix = Eigen::Matrix<double, kNv, kNv>;
using FootJacobian = Eigen::Matrix<double, 3, kNv>;

struct RobotData {
  RobotData() = default;
  explicit RobotData(const RobotModel& /*model*/) {}  // sizes are fixed by the quadruped layout

  // --- Kinematics (every algorithm fills these) ---
  std::array<Eigen::Matrix3d, kNumBodies> R_W_body;  // link frame -> world
  std::array<Eigen::Vector3d, kNumBodies> p_W_body;  // link origin in world [m]
  std::array<Eigen::Vector3d, kNumLegs> p_W_foot;    // foot point (sphere centre) in world [m]
  // --- Velocity kinematics (algorithms taking v) ---
  std::array<Vector6d, kNumBodies> v_body;         // spatial velocity, link coordinates
  std::array<Vector6d, kNumBodies> a_vp_body;      // spatial acceleration at zero generalized accel
  std::array<Eigen::Vector3d, kNumLegs> v_W_foot;  // foot point velocity in world [m/s]

  // --- Results ---
  MassMatrix M;        // joint-space inertia, M(q) [kg, kg m, kg m^2]
  VelocityVector h;    // bias C(q, v) v + g(q): M a + h = S^T tau + sum J^T f
  VelocityVector g;    // gravity part of h
  VelocityVector tau;  // InverseDynamics result (generalized forces, layout of v)
  std::array<FootJacobian, kNumLegs> J_W_foot;          // d v_W_foot / d v (3 x 18)
  std::array<Eigen::Vector3d, kNumLegs> Jdot_v_W_foot;  // dJ/dt * v [m/s^2], world
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();    // whole-robot CoM [m]
  Eigen::Vector3d v_W_com = Eigen::Vector3d::Zero();    // [m/s]
  Eigen::Vector3d L_W_com = Eigen::Vector3d::Zero();    // angular momentum about CoM [kg m^2/s]
  // Locked (composite) rotational inertia of the whole robot about its CoM, trunk axes [kg m^2]:
  // the single-rigid-body inertia of the current pose, e.g. for the MPC's body model.
  Eigen::Matrix3d I_B_com = Eigen::Matrix3d::Zero();

  // --- Scratch (valid only inside one call) ---
  std::array<Eigen::Matrix3d, kNumBodies> E_parent;  // parent -> link coordinate rotation
  std::array<Eigen::Vector3d, kNumBodies> r_parent;  // link origin in parent coordinates [m]
  std::array<Matrix6d, kNumBodies> inertia_composite;
  std::array<Vector6d, kNumBodies> a_body;
  std::array<Vector6d, kNumBodies> f_body;
  std::array<Vector6d, kNumBodies> f_gravity_body;
};

}  // namespace tvmpc::model
