#pragma once
// Single-leg kinematics, independent of the floating base.
// Frames: hip frame H of a leg = fixed to the trunk at the ab/ad joint origin, axes parallel to
// that joint's frame (for the Mini Cheetah URDF: parallel to the trunk frame B, x forward,
// y left, z up). Foot point = centre of the contact sphere (docs/model.md). q_leg = (ab/ad, hip,
// knee) [rad]; Jacobians map q_leg rates to foot-point velocity [m/s] in the named frame.
// All functions are allocation-free and never throw.

#include <Eigen/Core>

#include "common/model/coordinates.hpp"
#include "common/model/robot_model.hpp"

namespace tvmpc::model {

// --- Closed form (MIT's, docs/model.md). Valid when geometry.closed_form_exact. ---
Eigen::Vector3d ClosedFormFootPositionHip(const LegGeometry& geometry,
                                          const Eigen::Vector3d& q_leg);
void ClosedFormFootJacobianHip(const LegGeometry& geometry, const Eigen::Vector3d& q_leg,
                               Eigen::Vector3d* p_H_foot, Eigen::Matrix3d* J_H_foot);

enum class IkStatus {
  kOk,
  kOutOfReach,    // target too far/close or inside the ab/ad offset: nearest solution returned
  kNoClosedForm,  // geometry.closed_form_exact is false: q_leg untouched
};
const char* ToString(IkStatus status);

// Foot point in the hip frame -> q_leg on MIT's branch: knee angle >= 0 (knee behind the foot)
// and foot below the ab/ad axis. Round trip exact to ~1e-12 for reachable targets.
IkStatus ClosedFormLegIk(const LegGeometry& geometry, const Eigen::Vector3d& p_H_foot,
                         Eigen::Vector3d* q_leg);

// --- General chain from the URDF joint frames (any axes/offsets the loader accepts). ---
// Foot point and its 3x3 Jacobian in the hip frame H of `leg` (0..3).
ModelStatus LegKinematicsHip(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                             Eigen::Vector3d* p_H_foot, Eigen::Matrix3d* J_H_foot);
// Same in the trunk frame B.
ModelStatus LegKinematicsBody(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                              Eigen::Vector3d* p_B_foot, Eigen::Matrix3d* J_B_foot);

// Angular-velocity Jacobian of the leg's shank relative to the trunk (column k: axis of joint k),
// in B: omega_shank_B = omega_trunk_B + Jw_B * dq_leg.
ModelStatus LegShankAngularJacobianBody(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                                        Eigen::Matrix3d* Jw_B);
// The shank's material point at the bottom of the contact sphere (centre - foot_radius * n_B, with
// n_B the unit ground normal in B) and the Jacobian of its velocity relative to the trunk, in B.
// A foot that rolls without slipping has zero velocity at this point, while its sphere centre
// moves by omega_shank x (radius n): use it, not the centre, for leg odometry.
ModelStatus LegContactPointBody(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                                const Eigen::Vector3d& n_B, Eigen::Vector3d* p_B_contact,
                                Eigen::Matrix3d* J_B_contact);

}  // namespace tvmpc::model
