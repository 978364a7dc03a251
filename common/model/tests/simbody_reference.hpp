#pragma once
// Reference implementation for tests and benchmarks: a RobotModel rebuilt as a Simbody tree.
// Include only from targets marked tvmpc_uses_simbody().

#include <Simbody.h>

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/model/coordinates.hpp"
#include "common/model/robot_data.hpp"
#include "common/model/robot_model.hpp"

namespace tvmpc::model::test {

inline SimTK::Vec3 ToSimTK(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

inline SimTK::Rotation ToRotation(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return SimTK::Rotation(SimTK::Quaternion(q.w(), q.x(), q.y(), q.z()));
}

// The RobotModel rebuilt as a Simbody tree: Free mobilizer for the trunk, Pin joints (Pin
// rotates about the common z of its F and M frames, so both are turned to put z on the axis).
class SimbodyQuadruped {
 public:
  explicit SimbodyQuadruped(const RobotModel& model)
      : matter_(system_), forces_(system_), gravity_(forces_, matter_, ToSimTK(model.gravity_W)) {
    const auto mass = [](const RigidBodyInertia& b) {
      const Eigen::Matrix3d& I = b.inertia_com_kgm2;
      const SimTK::Inertia central(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
      return SimTK::MassProperties(b.mass_kg, ToSimTK(b.com_m),
                                   central.shiftFromMassCenter(ToSimTK(b.com_m), b.mass_kg));
    };
    mobods_.push_back(SimTK::MobilizedBody::Free(matter_.Ground(), SimTK::Transform(),
                                                 SimTK::Body::Rigid(mass(model.bodies[0])),
                                                 SimTK::Transform()));
    for (int b = 1; b < kNumBodies; ++b) {
      const JointModel& j = model.joints[b - 1];
      const SimTK::Rotation align(SimTK::UnitVec3(ToSimTK(j.axis)), SimTK::ZAxis);
      const SimTK::Transform X_PF(ToRotation(j.R_parent_joint) * align, ToSimTK(j.p_parent_joint));
      const SimTK::Transform X_BM(align, SimTK::Vec3(0));
      mobods_.push_back(SimTK::MobilizedBody::Pin(mobods_[j.parent_body], X_PF,
                                                  SimTK::Body::Rigid(mass(model.bodies[b])), X_BM));
    }
    system_.realizeTopology();
    state_ = system_.getDefaultState();
  }

  // Sets q, v (our coordinates) and builds P with u_simbody = P v.
  void Set(const ConfigVector& q, const VelocityVector& v) {
    const Eigen::Quaterniond quat(q(3), q(4), q(5), q(6));
    const Eigen::Matrix3d R = quat.normalized().toRotationMatrix();
    mobods_[0].setQToFitTransform(
        state_, SimTK::Transform(ToRotation(R), ToSimTK(Eigen::Vector3d(q.head<3>()))));
    for (int b = 1; b < kNumBodies; ++b) mobods_[b].setOneQ(state_, 0, q(kQJoints + b - 1));
    system_.realize(state_, SimTK::Stage::Position);
    const Eigen::Vector3d omega_W = R * v.segment<3>(kVBaseAngular);
    mobods_[0].setUToFitVelocity(
        state_,
        SimTK::SpatialVec(ToSimTK(omega_W), ToSimTK(Eigen::Vector3d(v.segment<3>(kVBaseLinear)))));
    for (int b = 1; b < kNumBodies; ++b) mobods_[b].setOneU(state_, 0, v(kVJoints + b - 1));
    system_.realize(state_, SimTK::Stage::Dynamics);
    P_.setZero();
    const int base = int(mobods_[0].getFirstUIndex(state_));
    P_.block<3, 3>(base, kVBaseAngular) = R;               // omega_W = R omega_B
    P_.block<3, 3>(base + 3, kVBaseLinear).setIdentity();  // v_W
    for (int b = 1; b < kNumBodies; ++b)
      P_(int(mobods_[b].getFirstUIndex(state_)), kVJoints + b - 1) = 1.0;
  }

  MassMatrix M() {
    SimTK::Matrix m;
    matter_.calcM(state_, m);
    MassMatrix out;
    for (int r = 0; r < kNv; ++r)
      for (int c = 0; c < kNv; ++c) out(r, c) = m(r, c);
    return P_.transpose() * out * P_;
  }

  // Residual M udot + C - applied(gravity) at udot = 0, mapped to our coordinates (the map
  // has zero time derivative along the motion: d/dt(R) omega_B = R (omega_B x omega_B) = 0).
  VelocityVector Bias() {
    const SimTK::Vector udot(kNv, 0.0);
    SimTK::Vector residual;
    matter_.calcResidualForceIgnoringConstraints(
        state_, system_.getMobilityForces(state_, SimTK::Stage::Dynamics),
        system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics), udot, residual);
    VelocityVector out;
    for (int i = 0; i < kNv; ++i) out(i) = residual[i];
    return P_.transpose() * out;
  }

  Eigen::Vector3d CenterOfMass() {
    return ToEigen(matter_.calcSystemMassCenterLocationInGround(state_));
  }
  Eigen::Vector3d CentralAngularMomentum() {
    return ToEigen(matter_.calcSystemCentralMomentum(state_)[0]);
  }
  // Whole-robot rotational inertia about the CoM, in ground axes.
  Eigen::Matrix3d CentralInertiaInGround() {
    const SimTK::Mat33 I =
        matter_.calcSystemMassPropertiesInGround(state_).calcCentralInertia().toMat33();
    Eigen::Matrix3d out;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out(r, c) = I(r, c);
    return out;
  }
  Eigen::Vector3d LinearMomentum() { return ToEigen(matter_.calcSystemCentralMomentum(state_)[1]); }

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::UniformGravity gravity_;
  std::vector<SimTK::MobilizedBody> mobods_;
  SimTK::State state_;
  MassMatrix P_;
};

}  // namespace tvmpc::model::test
