#pragma once
// Floating-base kinematics and dynamics of the quadruped over a const RobotModel and a
// RobotData workspace (Featherstone's algorithms, hand-written: docs/model.md explains why not
// Simbody). Coordinates: coordinates.hpp. Equation of motion in those coordinates:
//   M(q) a + h(q, v) = S^T tau_joints + sum_feet J_W_foot^T f_W_foot,
// with a = d/dt v, h = C(q, v) v + g(q), S selecting the 12 joint rows.
// Every function checks q (19) / v (18) / a (18) sizes on entry, returns a ModelStatus, never
// throws and never allocates (inputs should be plain vectors, not expressions). Results land in
// the named RobotData fields; the kinematics fields are refreshed by every call.

#include <Eigen/Core>

#include "common/model/coordinates.hpp"
#include "common/model/robot_data.hpp"
#include "common/model/robot_model.hpp"

namespace tvmpc::model {

using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

// Link poses and foot points (R_W_body, p_W_body, p_W_foot).
ModelStatus ForwardKinematics(const RobotModel& model, RobotData& data, const VectorRef& q);
// Plus velocities: v_body, a_vp_body, v_W_foot.
ModelStatus ForwardKinematics(const RobotModel& model, RobotData& data, const VectorRef& q,
                              const VectorRef& v);

// data.M by the composite-rigid-body algorithm (+ joint armature on the diagonal).
ModelStatus ComputeMassMatrix(const RobotModel& model, RobotData& data, const VectorRef& q);
// data.h = C(q, v) v + g(q) and data.g = g(q), by recursive Newton-Euler.
ModelStatus ComputeBias(const RobotModel& model, RobotData& data, const VectorRef& q,
                        const VectorRef& v);
// data.g only.
ModelStatus ComputeGravity(const RobotModel& model, RobotData& data, const VectorRef& q);
// data.tau = M(q) a + h(q, v) (RNEA, armature included).
ModelStatus InverseDynamics(const RobotModel& model, RobotData& data, const VectorRef& q,
                            const VectorRef& v, const VectorRef& a);
// data.J_W_foot (3 x 18 per foot, world frame), data.Jdot_v_W_foot, p_W_foot, v_W_foot.
ModelStatus ComputeFootJacobians(const RobotModel& model, RobotData& data, const VectorRef& q,
                                 const VectorRef& v);
// Everything a whole-body controller needs per tick, with one kinematics pass: M, h, g,
// foot Jacobians and Jdot*v, CoM position/velocity, centroidal angular momentum and the
// locked inertia about the CoM (I_B_com).
ModelStatus ComputeDynamics(const RobotModel& model, RobotData& data, const VectorRef& q,
                            const VectorRef& v);

// Ground contact point of a foot on a surface with unit normal n_W: the foot point is the
// sphere centre, so the contact is one radius along -n_W (flat ground: foot_radius_m below).
inline Eigen::Vector3d ContactPointWorld(const RobotModel& model, const Eigen::Vector3d& p_W_foot,
                                         const Eigen::Vector3d& n_W = Eigen::Vector3d::UnitZ()) {
  return p_W_foot - model.foot_radius_m * n_W;
}

// Jacobian (3 x 18, world) of the shank's material point at a foot's ground contact, ContactPointWorld(p_W_foot,
// n_W): the point where the ground force acts, one radius below the sphere centre. Mapping a force with the centre's
// J_W_foot instead shortens every lever by the radius: with the Mini Cheetah's 2 cm feet the delivered tangential
// force fell 10-13 % short of the planned one (docs/wbc.md). Requires the kinematics of `data` (ForwardKinematics or
// ComputeDynamics at the same q). No allocation.
void ContactPointJacobian(const RobotModel& model, const RobotData& data, int leg, const Eigen::Vector3d& n_W,
                          FootJacobian* J);

}  // namespace tvmpc::model
