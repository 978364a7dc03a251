#include "common/model/dynamics.hpp"

#include <Eigen/Geometry>

namespace tvmpc::model {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Spatial algebra (Featherstone). A parent->child transform is (E, r): E rotates parent
// coordinates into child coordinates, r is the child origin in parent coordinates.

Matrix3d Skew(const Vector3d& v) {
  Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Vector6d MotionToChild(const Matrix3d& E, const Vector3d& r, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = E * m.head<3>();
  out.tail<3>() = E * (m.tail<3>() - r.cross(m.head<3>()));
  return out;
}

Vector6d ForceToParent(const Matrix3d& E, const Vector3d& r, const Vector6d& f) {
  Vector6d out;
  out.tail<3>() = E.transpose() * f.tail<3>();
  out.head<3>() = E.transpose() * f.head<3>() + r.cross(out.tail<3>());
  return out;
}

Matrix6d MotionTransform(const Matrix3d& E, const Vector3d& r) {
  Matrix6d X;
  X.topLeftCorner<3, 3>() = E;
  X.topRightCorner<3, 3>().setZero();
  X.bottomLeftCorner<3, 3>() = -E * Skew(r);
  X.bottomRightCorner<3, 3>() = E;
  return X;
}

// v x m (motion cross motion) and v x* f (motion cross force).
Vector6d CrossMotion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

Vector6d CrossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

// Spatial inertia (link coordinates, about the link origin) times a motion vector.
Vector6d InertiaTimes(const RigidBodyInertia& b, const Vector6d& m) {
  Vector6d out;
  out.tail<3>() = b.mass_kg * (m.tail<3>() - b.com_m.cross(m.head<3>()));
  out.head<3>() = b.inertia_com_kgm2 * m.head<3>() + b.com_m.cross(out.tail<3>());
  return out;
}

Matrix6d InertiaMatrix(const RigidBodyInertia& b) {
  const Matrix3d c = Skew(b.com_m);
  Matrix6d I;
  I.topLeftCorner<3, 3>() = b.inertia_com_kgm2 + b.mass_kg * c * c.transpose();
  I.topRightCorner<3, 3>() = b.mass_kg * c;
  I.bottomLeftCorner<3, 3>() = b.mass_kg * c.transpose();
  I.bottomRightCorner<3, 3>() = b.mass_kg * Matrix3d::Identity();
  return I;
}

Vector6d AngularMotion(const Vector3d& axis, double rate) {
  Vector6d m;
  m.head<3>() = axis * rate;
  m.tail<3>().setZero();
  return m;
}

ModelStatus Poses(const RobotModel& model, RobotData& d, const VectorRef& q) {
  if (q.size() != kNq) return ModelStatus::kWrongSize;
  if (!BaseRotation(q, &d.R_W_body[0])) return ModelStatus::kBadQuaternion;
  d.p_W_body[0] = q.segment<3>(kQBasePosition);
  for (int b = 1; b < kNumBodies; ++b) {
    const JointModel& j = model.joints[b - 1];
    const int parent = j.parent_body;
    const Matrix3d R_parent_body =
        j.R_parent_joint * Eigen::AngleAxisd(q(kQJoints + b - 1), j.axis).toRotationMatrix();
    d.E_parent[b] = R_parent_body.transpose();
    d.r_parent[b] = j.p_parent_joint;
    d.R_W_body[b] = d.R_W_body[parent] * R_parent_body;
    d.p_W_body[b] = d.p_W_body[parent] + d.R_W_body[parent] * j.p_parent_joint;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int shank = model.legs[leg].bodies[2];
    d.p_W_foot[leg] = d.p_W_body[shank] + d.R_W_body[shank] * model.legs[leg].p_shank_foot;
  }
  return ModelStatus::kOk;
}

// Requires Poses(). Link velocities and the accelerations at zero generalized acceleration.
ModelStatus Velocities(const RobotModel& model, RobotData& d, const VectorRef& v) {
  if (v.size() != kNv) return ModelStatus::kWrongSize;
  const Vector3d omega_B = v.segment<3>(kVBaseAngular);
  const Vector3d v_B = d.R_W_body[0].transpose() * v.segment<3>(kVBaseLinear);
  d.v_body[0] << omega_B, v_B;
  // d/dt (R_WB^T v_W) at a_W = 0 is -omega_B x v_B.
  d.a_vp_body[0] << Vector3d::Zero(), -omega_B.cross(v_B);
  for (int b = 1; b < kNumBodies; ++b) {
    const JointModel& j = model.joints[b - 1];
    const int parent = j.parent_body;
    const Vector6d joint_motion = AngularMotion(j.axis, v(kVJoints + b - 1));
    d.v_body[b] = MotionToChild(d.E_parent[b], d.r_parent[b], d.v_body[parent]) + joint_motion;
    d.a_vp_body[b] = MotionToChild(d.E_parent[b], d.r_parent[b], d.a_vp_body[parent]) +
                     CrossMotion(d.v_body[b], joint_motion);
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int shank = model.legs[leg].bodies[2];
    const Vector3d& p = model.legs[leg].p_shank_foot;
    const Vector3d v_point = d.v_body[shank].tail<3>() + d.v_body[shank].head<3>().cross(p);
    d.v_W_foot[leg] = d.R_W_body[shank] * v_point;
  }
  return ModelStatus::kOk;
}

// Backward pass of RNEA: projects link forces on the joints and the floating base.
void ProjectForces(const RobotModel& model, RobotData& d, std::array<Vector6d, kNumBodies>& f,
                   VelocityVector& out) {
  for (int b = kNumBodies - 1; b >= 1; --b) {
    const JointModel& j = model.joints[b - 1];
    out(kVJoints + b - 1) = j.axis.dot(f[b].head<3>());
    f[j.parent_body] += ForceToParent(d.E_parent[b], d.r_parent[b], f[b]);
  }
  // Power pairing: v_B . f_B = v_W . (R f_B), so the linear row is the force in world.
  out.segment<3>(kVBaseLinear) = d.R_W_body[0] * f[0].tail<3>();
  out.segment<3>(kVBaseAngular) = f[0].head<3>();
}

// Requires Poses() and Velocities(): data.h and data.g.
void BiasFromKinematics(const RobotModel& model, RobotData& d) {
  d.a_body[0] << Vector3d::Zero(), -(d.R_W_body[0].transpose() * model.gravity_W);
  for (int b = 1; b < kNumBodies; ++b) {
    d.a_body[b] =
        MotionToChild(d.E_parent[b], d.r_parent[b], d.a_body[model.joints[b - 1].parent_body]);
  }
  for (int b = 0; b < kNumBodies; ++b) {
    const RigidBodyInertia& I = model.bodies[b];
    d.f_gravity_body[b] = InertiaTimes(I, d.a_body[b]);
    d.f_body[b] = InertiaTimes(I, d.a_vp_body[b]) + d.f_gravity_body[b] +
                  CrossForce(d.v_body[b], InertiaTimes(I, d.v_body[b]));
  }
  ProjectForces(model, d, d.f_body, d.h);
  ProjectForces(model, d, d.f_gravity_body, d.g);
}

void GravityFromKinematics(const RobotModel& model, RobotData& d) {
  d.a_body[0] << Vector3d::Zero(), -(d.R_W_body[0].transpose() * model.gravity_W);
  for (int b = 1; b < kNumBodies; ++b) {
    d.a_body[b] =
        MotionToChild(d.E_parent[b], d.r_parent[b], d.a_body[model.joints[b - 1].parent_body]);
  }
  for (int b = 0; b < kNumBodies; ++b)
    d.f_gravity_body[b] = InertiaTimes(model.bodies[b], d.a_body[b]);
  ProjectForces(model, d, d.f_gravity_body, d.g);
}

// Requires Poses(): composite-rigid-body algorithm into data.M.
void MassMatrixFromKinematics(const RobotModel& model, RobotData& d) {
  d.M.setZero();  // entries of joints on different legs stay zero
  for (int b = 0; b < kNumBodies; ++b) d.inertia_composite[b] = InertiaMatrix(model.bodies[b]);
  for (int b = kNumBodies - 1; b >= 1; --b) {
    const Matrix6d X = MotionTransform(d.E_parent[b], d.r_parent[b]);
    d.inertia_composite[model.joints[b - 1].parent_body] +=
        X.transpose() * d.inertia_composite[b] * X;
  }
  const Matrix3d& R = d.R_W_body[0];
  const Matrix6d& Ic0 = d.inertia_composite[0];  // (angular, linear) blocks, trunk coordinates
  d.M.block<3, 3>(kVBaseLinear, kVBaseLinear) = R * Ic0.bottomRightCorner<3, 3>() * R.transpose();
  d.M.block<3, 3>(kVBaseLinear, kVBaseAngular) = R * Ic0.bottomLeftCorner<3, 3>();
  d.M.block<3, 3>(kVBaseAngular, kVBaseLinear) =
      d.M.block<3, 3>(kVBaseLinear, kVBaseAngular).transpose();
  d.M.block<3, 3>(kVBaseAngular, kVBaseAngular) = Ic0.topLeftCorner<3, 3>();
  for (int b = 1; b < kNumBodies; ++b) {
    const JointModel& jb = model.joints[b - 1];
    const int col = kVJoints + b - 1;
    Vector6d F = d.inertia_composite[b].leftCols<3>() * jb.axis;
    d.M(col, col) = jb.axis.dot(F.head<3>()) + jb.armature_kgm2;
    int k = b;
    while (model.joints[k - 1].parent_body != 0) {
      F = ForceToParent(d.E_parent[k], d.r_parent[k], F);
      k = model.joints[k - 1].parent_body;
      const int row = kVJoints + k - 1;
      d.M(row, col) = model.joints[k - 1].axis.dot(F.head<3>());
      d.M(col, row) = d.M(row, col);
    }
    F = ForceToParent(d.E_parent[k], d.r_parent[k], F);
    d.M.block<3, 1>(kVBaseLinear, col) = R * F.tail<3>();
    d.M.block<3, 1>(kVBaseAngular, col) = F.head<3>();
    d.M.block<1, 3>(col, kVBaseLinear) = d.M.block<3, 1>(kVBaseLinear, col).transpose();
    d.M.block<1, 3>(col, kVBaseAngular) = d.M.block<3, 1>(kVBaseAngular, col).transpose();
  }
}

// Jacobian (world) of the material point of leg `leg`'s shank now at p (world). Requires Poses().
void ShankPointJacobian(const RobotModel& model, const RobotData& d, int leg, const Vector3d& p, FootJacobian* J) {
  const LegModel& lm = model.legs[leg];
  J->setZero();
  J->block<3, 3>(0, kVBaseLinear).setIdentity();
  J->block<3, 3>(0, kVBaseAngular) = -Skew(p - d.p_W_body[0]) * d.R_W_body[0];
  for (int k = 0; k < kJointsPerLeg; ++k) {
    const int b = lm.bodies[k];
    J->col(kVJoints + b - 1) = (d.R_W_body[b] * model.joints[b - 1].axis).cross(p - d.p_W_body[b]);
  }
}

// Requires Poses() and Velocities().
void FootJacobiansFromKinematics(const RobotModel& model, RobotData& d) {
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegModel& lm = model.legs[leg];
    ShankPointJacobian(model, d, leg, d.p_W_foot[leg], &d.J_W_foot[leg]);
    const int shank = lm.bodies[2];
    const Vector3d omega = d.v_body[shank].head<3>();
    const Vector3d& r = lm.p_shank_foot;
    const Vector3d v_point = d.v_body[shank].tail<3>() + omega.cross(r);
    const Vector3d a_point =
        d.a_vp_body[shank].tail<3>() + d.a_vp_body[shank].head<3>().cross(r) + omega.cross(v_point);
    d.Jdot_v_W_foot[leg] = d.R_W_body[shank] * a_point;
  }
}

// Requires Poses() and MassMatrixFromKinematics().
void CentroidalFromMassMatrix(const RobotModel& model, RobotData& d, const VectorRef& v) {
  Vector3d weighted = Vector3d::Zero();
  for (int b = 0; b < kNumBodies; ++b) {
    weighted += model.bodies[b].mass_kg * (d.p_W_body[b] + d.R_W_body[b] * model.bodies[b].com_m);
  }
  d.p_W_com = weighted / model.total_mass_kg;
  const Vector3d momentum_W = d.M.middleRows<3>(kVBaseLinear) * v;
  const Vector3d angular_B = d.M.middleRows<3>(kVBaseAngular) * v;  // about the trunk origin
  d.v_W_com = momentum_W / model.total_mass_kg;
  d.L_W_com = d.R_W_body[0] * angular_B - (d.p_W_com - d.p_W_body[0]).cross(momentum_W);
  // Composite inertia about the trunk origin, shifted to the CoM (parallel axis).
  const Matrix3d c = Skew(d.R_W_body[0].transpose() * (d.p_W_com - d.p_W_body[0]));
  d.I_B_com =
      d.inertia_composite[0].topLeftCorner<3, 3>() - model.total_mass_kg * c * c.transpose();
}

}  // namespace

ModelStatus ForwardKinematics(const RobotModel& model, RobotData& data, const VectorRef& q) {
  return Poses(model, data, q);
}

ModelStatus ForwardKinematics(const RobotModel& model, RobotData& data, const VectorRef& q,
                              const VectorRef& v) {
  const ModelStatus status = Poses(model, data, q);
  if (status != ModelStatus::kOk) return status;
  return Velocities(model, data, v);
}

ModelStatus ComputeMassMatrix(const RobotModel& model, RobotData& data, const VectorRef& q) {
  const ModelStatus status = Poses(model, data, q);
  if (status == ModelStatus::kOk) MassMatrixFromKinematics(model, data);
  return status;
}

ModelStatus ComputeBias(const RobotModel& model, RobotData& data, const VectorRef& q,
                        const VectorRef& v) {
  const ModelStatus status = ForwardKinematics(model, data, q, v);
  if (status == ModelStatus::kOk) BiasFromKinematics(model, data);
  return status;
}

ModelStatus ComputeGravity(const RobotModel& model, RobotData& data, const VectorRef& q) {
  const ModelStatus status = Poses(model, data, q);
  if (status == ModelStatus::kOk) GravityFromKinematics(model, data);
  return status;
}

ModelStatus InverseDynamics(const RobotModel& model, RobotData& data, const VectorRef& q,
                            const VectorRef& v, const VectorRef& a) {
  if (a.size() != kNv) return ModelStatus::kWrongSize;
  const ModelStatus status = ForwardKinematics(model, data, q, v);
  if (status != ModelStatus::kOk) return status;
  RobotData& d = data;
  const Matrix3d& R = d.R_W_body[0];
  const Vector3d omega_B = v.segment<3>(kVBaseAngular);
  const Vector3d v_B = d.v_body[0].tail<3>();
  d.a_body[0] << a.segment<3>(kVBaseAngular),
      R.transpose() * (a.segment<3>(kVBaseLinear) - model.gravity_W) - omega_B.cross(v_B);
  for (int b = 1; b < kNumBodies; ++b) {
    const JointModel& j = model.joints[b - 1];
    d.a_body[b] = MotionToChild(d.E_parent[b], d.r_parent[b], d.a_body[j.parent_body]) +
                  AngularMotion(j.axis, a(kVJoints + b - 1)) +
                  CrossMotion(d.v_body[b], AngularMotion(j.axis, v(kVJoints + b - 1)));
  }
  for (int b = 0; b < kNumBodies; ++b) {
    const RigidBodyInertia& I = model.bodies[b];
    d.f_body[b] =
        InertiaTimes(I, d.a_body[b]) + CrossForce(d.v_body[b], InertiaTimes(I, d.v_body[b]));
  }
  ProjectForces(model, d, d.f_body, d.tau);
  for (int j = 0; j < kNumJoints; ++j)
    d.tau(kVJoints + j) += model.joints[j].armature_kgm2 * a(kVJoints + j);
  return ModelStatus::kOk;
}

ModelStatus ComputeFootJacobians(const RobotModel& model, RobotData& data, const VectorRef& q,
                                 const VectorRef& v) {
  const ModelStatus status = ForwardKinematics(model, data, q, v);
  if (status == ModelStatus::kOk) FootJacobiansFromKinematics(model, data);
  return status;
}

ModelStatus ComputeDynamics(const RobotModel& model, RobotData& data, const VectorRef& q,
                            const VectorRef& v) {
  const ModelStatus status = ForwardKinematics(model, data, q, v);
  if (status != ModelStatus::kOk) return status;
  MassMatrixFromKinematics(model, data);
  BiasFromKinematics(model, data);
  FootJacobiansFromKinematics(model, data);
  CentroidalFromMassMatrix(model, data, v);
  return ModelStatus::kOk;
}

void ContactPointJacobian(const RobotModel& model, const RobotData& d, int leg, const Vector3d& n_W, FootJacobian* J) {
  ShankPointJacobian(model, d, leg, ContactPointWorld(model, d.p_W_foot[leg], n_W), J);
}

}  // namespace tvmpc::model
