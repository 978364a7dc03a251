#include "common/model/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace tvmpc::model {

Eigen::Vector3d ClosedFormFootPositionHip(const LegGeometry& g, const Eigen::Vector3d& q) {
  Eigen::Vector3d p;
  ClosedFormFootJacobianHip(g, q, &p, nullptr);
  return p;
}

void ClosedFormFootJacobianHip(const LegGeometry& g, const Eigen::Vector3d& q, Eigen::Vector3d* p,
                               Eigen::Matrix3d* J) {
  const double s1 = std::sin(q(0)), c1 = std::cos(q(0));
  const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const double s23 = std::sin(q(1) + q(2)), c23 = std::cos(q(1) + q(2));
  const double lateral = (g.l1_m + g.l4_m) * g.side_sign;  // signed y offset of the foot
  const double along = g.l3_m * s23 + g.l2_m * s2;         // forward reach in the leg plane
  const double down = g.l3_m * c23 + g.l2_m * c2;          // downward reach in the leg plane
  if (p != nullptr) *p << along, lateral * c1 + down * s1, lateral * s1 - down * c1;
  if (J != nullptr) {
    *J << 0.0, down, g.l3_m * c23,                                   //
        -lateral * s1 + down * c1, -along * s1, -g.l3_m * s23 * s1,  //
        lateral * c1 + down * s1, along * c1, g.l3_m * s23 * c1;
  }
}

const char* ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kOk:
      return "ok";
    case IkStatus::kOutOfReach:
      return "out of reach";
    case IkStatus::kNoClosedForm:
      return "leg geometry has no closed form";
  }
  return "unknown";
}

IkStatus ClosedFormLegIk(const LegGeometry& g, const Eigen::Vector3d& p, Eigen::Vector3d* q) {
  if (!g.closed_form_exact) return IkStatus::kNoClosedForm;
  IkStatus status = IkStatus::kOk;
  const double lateral = (g.l1_m + g.l4_m) * g.side_sign;
  // (p_y, p_z) = Rx(q1) * (lateral, -down): the y-z distance fixes `down`, then q1.
  double down_sq = p.y() * p.y() + p.z() * p.z() - lateral * lateral;
  if (down_sq < 0.0) {
    down_sq = 0.0;
    status = IkStatus::kOutOfReach;
  }
  const double down = std::sqrt(down_sq);
  const double q1 = std::atan2(p.z(), p.y()) - std::atan2(-down, lateral);
  // Planar two-link: (along, down) = reach of thigh l2 and shank l3.
  const double along = p.x();
  const double r_sq = along * along + down * down;
  double c3 = (r_sq - g.l2_m * g.l2_m - g.l3_m * g.l3_m) / (2.0 * g.l2_m * g.l3_m);
  if (c3 > 1.0 || c3 < -1.0) {
    c3 = std::clamp(c3, -1.0, 1.0);
    status = IkStatus::kOutOfReach;
  }
  const double q3 = std::acos(c3);
  const double q2 =
      std::atan2(along, down) - std::atan2(g.l3_m * std::sin(q3), g.l2_m + g.l3_m * c3);
  *q << std::remainder(q1, 2.0 * M_PI), std::remainder(q2, 2.0 * M_PI), q3;
  return status;
}

namespace {

// Foot point, its Jacobian and the shank's angular-velocity Jacobian (joint axes), all in H.
void LegChainHip(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg, Eigen::Vector3d* p_H_foot,
                 Eigen::Matrix3d* J_H_foot, Eigen::Matrix3d* Jw_H) {
  const LegModel& lm = model.legs[leg];
  // Pose of each joint frame (after its rotation) in H; the ab/ad frame is H rotated by q1.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_H;  // column k: axis of joint k in H
  Eigen::Matrix3d origins_H;
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const JointModel& j = model.joints[lm.bodies[k] - 1];
    if (k > 0) {
      origin += R * j.p_parent_joint;
      R = R * j.R_parent_joint;
    }
    axes_H.col(k) = R * j.axis;
    origins_H.col(k) = origin;
    R = R * Eigen::AngleAxisd(q_leg(k), j.axis).toRotationMatrix();
  }
  const Eigen::Vector3d p = origin + R * lm.p_shank_foot;
  if (p_H_foot != nullptr) *p_H_foot = p;
  if (J_H_foot != nullptr) {
    for (int k = 0; k < kJointsPerLeg; ++k) {
      J_H_foot->col(k) = axes_H.col(k).cross(p - origins_H.col(k));
    }
  }
  if (Jw_H != nullptr) *Jw_H = axes_H;
}

}  // namespace

ModelStatus LegKinematicsHip(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                             Eigen::Vector3d* p_H_foot, Eigen::Matrix3d* J_H_foot) {
  if (leg < 0 || leg >= kNumLegs) return ModelStatus::kBadIndex;
  LegChainHip(model, leg, q_leg, p_H_foot, J_H_foot, nullptr);
  return ModelStatus::kOk;
}

ModelStatus LegKinematicsBody(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                              Eigen::Vector3d* p_B_foot, Eigen::Matrix3d* J_B_foot) {
  Eigen::Vector3d p_H;
  Eigen::Matrix3d J_H;
  const ModelStatus status = LegKinematicsHip(model, leg, q_leg, &p_H, &J_H);
  if (status != ModelStatus::kOk) return status;
  const LegModel& lm = model.legs[leg];
  if (p_B_foot != nullptr) *p_B_foot = lm.p_trunk_hip + lm.R_trunk_hip * p_H;
  if (J_B_foot != nullptr) *J_B_foot = lm.R_trunk_hip * J_H;
  return ModelStatus::kOk;
}

ModelStatus LegShankAngularJacobianBody(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                                        Eigen::Matrix3d* Jw_B) {
  if (leg < 0 || leg >= kNumLegs) return ModelStatus::kBadIndex;
  Eigen::Matrix3d Jw_H;
  LegChainHip(model, leg, q_leg, nullptr, nullptr, &Jw_H);
  *Jw_B = model.legs[leg].R_trunk_hip * Jw_H;
  return ModelStatus::kOk;
}

ModelStatus LegContactPointBody(const RobotModel& model, int leg, const Eigen::Vector3d& q_leg,
                                const Eigen::Vector3d& n_B, Eigen::Vector3d* p_B_contact,
                                Eigen::Matrix3d* J_B_contact) {
  if (leg < 0 || leg >= kNumLegs) return ModelStatus::kBadIndex;
  Eigen::Vector3d p_H;
  Eigen::Matrix3d J_H, Jw_H;
  LegChainHip(model, leg, q_leg, &p_H, &J_H, &Jw_H);
  const LegModel& lm = model.legs[leg];
  const Eigen::Vector3d d_B = -model.foot_radius_m * n_B;  // sphere centre -> contact point
  if (p_B_contact != nullptr) *p_B_contact = lm.p_trunk_hip + lm.R_trunk_hip * p_H + d_B;
  if (J_B_contact != nullptr) {
    const Eigen::Matrix3d Jw_B = lm.R_trunk_hip * Jw_H;
    const Eigen::Matrix3d J_B = lm.R_trunk_hip * J_H;
    for (int k = 0; k < kJointsPerLeg; ++k) J_B_contact->col(k) = J_B.col(k) + Jw_B.col(k).cross(d_B);
  }
  return ModelStatus::kOk;
}

}  // namespace tvmpc::model
