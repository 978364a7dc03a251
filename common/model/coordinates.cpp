#include "common/model/coordinates.hpp"

#include <cmath>

namespace tvmpc::model {

const char* ToString(ModelStatus status) {
  switch (status) {
    case ModelStatus::kOk:
      return "ok";
    case ModelStatus::kWrongSize:
      return "wrong input size";
    case ModelStatus::kBadQuaternion:
      return "bad base quaternion";
    case ModelStatus::kBadIndex:
      return "leg index out of range";
  }
  return "unknown";
}

bool BaseRotation(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Matrix3d* R_WB) {
  const Eigen::Quaterniond quat(q(kQBaseQuaternion), q(kQBaseQuaternion + 1),
                                q(kQBaseQuaternion + 2), q(kQBaseQuaternion + 3));
  const double norm = quat.norm();
  if (!std::isfinite(norm) || norm < 0.9 || norm > 1.1) {
    R_WB->setIdentity();
    return false;
  }
  *R_WB = quat.normalized().toRotationMatrix();
  return true;
}

ConfigVector NeutralConfiguration(const Eigen::Vector3d& p_W_base, const Eigen::Vector3d& q_leg) {
  ConfigVector q;
  q.segment<3>(kQBasePosition) = p_W_base;
  q.segment<4>(kQBaseQuaternion) << 1.0, 0.0, 0.0, 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) q.segment<3>(kQJoints + 3 * leg) = q_leg;
  return q;
}

ModelStatus IntegrateConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                                   Eigen::Ref<Eigen::VectorXd> q_out) {
  if (q.size() != kNq || v.size() != kNv || q_out.size() != kNq) return ModelStatus::kWrongSize;
  const Eigen::Quaterniond quat(q(kQBaseQuaternion), q(kQBaseQuaternion + 1),
                                q(kQBaseQuaternion + 2), q(kQBaseQuaternion + 3));
  const double norm = quat.norm();
  if (!std::isfinite(norm) || norm < 0.9 || norm > 1.1) return ModelStatus::kBadQuaternion;
  const Eigen::Vector3d rotation = v.segment<3>(kVBaseAngular) * dt;
  const double angle = rotation.norm();
  Eigen::Quaterniond delta = Eigen::Quaterniond::Identity();
  if (angle > 0.0) delta = Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle));
  const Eigen::Quaterniond next = (quat.normalized() * delta).normalized();
  q_out.segment<3>(kQBasePosition) = q.segment<3>(kQBasePosition) + v.segment<3>(kVBaseLinear) * dt;
  q_out(kQBaseQuaternion) = next.w();
  q_out(kQBaseQuaternion + 1) = next.x();
  q_out(kQBaseQuaternion + 2) = next.y();
  q_out(kQBaseQuaternion + 3) = next.z();
  q_out.segment<kNumJoints>(kQJoints) =
      q.segment<kNumJoints>(kQJoints) + v.segment<kNumJoints>(kVJoints) * dt;
  return ModelStatus::kOk;
}

}  // namespace tvmpc::model
