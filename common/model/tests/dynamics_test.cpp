// Floating-base dynamics: mass matrix, bias and gravity against Simbody's own computations on
// the same RobotModel (100 seeded random states, 1e-9 relative), internal consistency
// (RNEA = M a + h, symmetric positive definite M) and centroidal quantities.

#include <gtest/gtest.h>

#include "common/model/dynamics.hpp"
#include "common/model/tests/model_test_support.hpp"
#include "common/model/tests/simbody_reference.hpp"

namespace tvmpc::model::test {
namespace {

constexpr int kSamples = 100;
constexpr double kSimbodyTolerance = 1e-9;  // relative to max(1, max|entry|)

class DynamicsTest : public ::testing::Test {
 protected:
  const RobotModel model_ = LoadRobotModel(UrdfPath());
  RobotData data_{model_};
};

TEST_F(DynamicsTest, MatchesSimbody) {
  SimbodyQuadruped sim(model_);
  RandomState rs(21);
  double worst_M = 0.0, worst_h = 0.0, worst_g = 0.0, worst_com = 0.0,
         worst_L = 0.0;  // com: CoM + I_B_com
  for (int i = 0; i < kSamples; ++i) {
    const ConfigVector q = rs.Config();
    const VelocityVector v = rs.Velocity();
    ASSERT_EQ(ComputeDynamics(model_, data_, q, v), ModelStatus::kOk);
    sim.Set(q, v);
    worst_M = std::max(worst_M, RelativeError(data_.M, sim.M()));
    worst_h = std::max(worst_h, RelativeError(data_.h, sim.Bias()));
    worst_com = std::max(worst_com, RelativeError(data_.p_W_com, sim.CenterOfMass()));
    worst_L = std::max(worst_L, RelativeError(data_.L_W_com, sim.CentralAngularMomentum()));
    worst_L = std::max(worst_L,
                       RelativeError(model_.total_mass_kg * data_.v_W_com, sim.LinearMomentum()));
    const Eigen::Matrix3d& R = data_.R_W_body[0];
    worst_com = std::max(
        worst_com, RelativeError(R * data_.I_B_com * R.transpose(), sim.CentralInertiaInGround()));
    sim.Set(q, VelocityVector::Zero());
    worst_g = std::max(worst_g, RelativeError(data_.g, sim.Bias()));
  }
  EXPECT_LT(worst_M, kSimbodyTolerance);
  EXPECT_LT(worst_h, kSimbodyTolerance);
  EXPECT_LT(worst_g, kSimbodyTolerance);
  EXPECT_LT(worst_com, kSimbodyTolerance);
  EXPECT_LT(worst_L, kSimbodyTolerance);
  RecordProperty("worst_M", std::to_string(worst_M));
  std::printf("Simbody agreement (max relative): M %.2e  h %.2e  g %.2e  com %.2e  momentum %.2e\n",
              worst_M, worst_h, worst_g, worst_com, worst_L);
}

TEST_F(DynamicsTest, SeparateEntryPointsAgreeWithComputeDynamics) {
  RandomState rs(22);
  RobotData other(model_);
  for (int i = 0; i < 20; ++i) {
    const ConfigVector q = rs.Config();
    const VelocityVector v = rs.Velocity();
    ASSERT_EQ(ComputeDynamics(model_, data_, q, v), ModelStatus::kOk);
    ASSERT_EQ(ComputeMassMatrix(model_, other, q), ModelStatus::kOk);
    EXPECT_LT(RelativeError(other.M, data_.M), 1e-15);
    ASSERT_EQ(ComputeBias(model_, other, q, v), ModelStatus::kOk);
    EXPECT_LT(RelativeError(other.h, data_.h), 1e-15);
    ASSERT_EQ(ComputeGravity(model_, other, q), ModelStatus::kOk);
    EXPECT_LT(RelativeError(other.g, data_.g), 1e-15);
    ASSERT_EQ(ComputeFootJacobians(model_, other, q, v), ModelStatus::kOk);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LT(RelativeError(other.J_W_foot[leg], data_.J_W_foot[leg]), 1e-15);
      EXPECT_LT(RelativeError(other.Jdot_v_W_foot[leg], data_.Jdot_v_W_foot[leg]), 1e-15);
    }
  }
}

TEST_F(DynamicsTest, InverseDynamicsEqualsMassMatrixTimesAccelerationPlusBias) {
  RobotModelOptions options;
  options.joint_armature_kgm2 = kMiniCheetahRotorArmatureKgm2;
  const RobotModel with_rotors = LoadRobotModel(UrdfPath(), options);
  RandomState rs(23);
  for (const RobotModel* m : {&model_, &with_rotors}) {
    RobotData d(*m);
    for (int i = 0; i < kSamples; ++i) {
      const ConfigVector q = rs.Config();
      const VelocityVector v = rs.Velocity();
      const VelocityVector a = rs.Velocity(10.0);
      ASSERT_EQ(ComputeDynamics(*m, d, q, v), ModelStatus::kOk);
      const VelocityVector expected = d.M * a + d.h;
      ASSERT_EQ(InverseDynamics(*m, d, q, v, a), ModelStatus::kOk);
      EXPECT_LT(RelativeError(d.tau, expected), 1e-12);
    }
  }
  // Armature only adds to the joint diagonal.
  const ConfigVector q = rs.Config();
  RobotData plain(model_), rotors(with_rotors);
  ComputeMassMatrix(model_, plain, q);
  ComputeMassMatrix(with_rotors, rotors, q);
  MassMatrix diff = rotors.M - plain.M;
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(diff(kVJoints + j, kVJoints + j), with_rotors.joints[j].armature_kgm2, 1e-15);
    diff(kVJoints + j, kVJoints + j) = 0.0;
  }
  EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-15);
}

TEST_F(DynamicsTest, MassMatrixSymmetricPositiveDefiniteWithTotalMass) {
  RandomState rs(24);
  for (int i = 0; i < kSamples; ++i) {
    ASSERT_EQ(ComputeMassMatrix(model_, data_, rs.Config()), ModelStatus::kOk);
    EXPECT_LT((data_.M - data_.M.transpose()).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_EQ(Eigen::LLT<MassMatrix>(data_.M).info(), Eigen::Success);
    EXPECT_LT((data_.M.topLeftCorner<3, 3>() - model_.total_mass_kg * Eigen::Matrix3d::Identity())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
    // Joints of different legs are not coupled through M.
    EXPECT_EQ((data_.M.block<3, 3>(kVJoints, kVJoints + 3).cwiseAbs().maxCoeff()), 0.0);
  }
}

TEST_F(DynamicsTest, GravityOnBaseIsWeight) {
  RandomState rs(25);
  const ConfigVector q = rs.Config();
  ASSERT_EQ(ComputeGravity(model_, data_, q), ModelStatus::kOk);
  EXPECT_NEAR(data_.g(kVBaseLinear + 2), model_.total_mass_kg * 9.81, 1e-12);
  EXPECT_NEAR(data_.g(kVBaseLinear), 0.0, 1e-12);
}

TEST_F(DynamicsTest, CenterOfMassVelocityMatchesFiniteDifference) {
  RandomState rs(26);
  const double h = 1e-6;
  for (int i = 0; i < 20; ++i) {
    const ConfigVector q = rs.Config();
    const VelocityVector v = rs.Velocity();
    ConfigVector qp, qm;
    IntegrateConfiguration(q, v, h, qp);
    IntegrateConfiguration(q, v, -h, qm);
    RobotData plus(model_), minus(model_);
    ComputeDynamics(model_, plus, qp, v);
    ComputeDynamics(model_, minus, qm, v);
    ASSERT_EQ(ComputeDynamics(model_, data_, q, v), ModelStatus::kOk);
    EXPECT_LT(RelativeError((plus.p_W_com - minus.p_W_com) / (2 * h), data_.v_W_com), 1e-8);
  }
}

TEST_F(DynamicsTest, StandingLockedInertiaIsPlausible) {
  // Stand pose: legs add to the trunk's own inertia; pitch/yaw dominate roll (long body).
  const ConfigVector q =
      NeutralConfiguration(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, -0.8, 1.6));
  ASSERT_EQ(ComputeDynamics(model_, data_, q, VelocityVector::Zero()), ModelStatus::kOk);
  const Eigen::Vector3d diag = data_.I_B_com.diagonal();
  std::printf("stand-pose locked inertia about CoM: diag %.4f %.4f %.4f kg m^2\n", diag.x(),
              diag.y(), diag.z());
  EXPECT_GT(diag.x(), model_.bodies[0].inertia_com_kgm2(0, 0));
  EXPECT_GT(diag.y(), diag.x());
  EXPECT_GT(diag.z(), diag.x());
  EXPECT_LT((data_.I_B_com - data_.I_B_com.transpose()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST_F(DynamicsTest, StandingPoseContactPointsOnGround) {
  // Stand pose with the trunk at the height that puts the sphere bottoms on z = 0.
  const Eigen::Vector3d q_leg(0, -0.8, 1.6);
  const double height = (0.209 + 0.195) * std::cos(0.8) + model_.foot_radius_m;
  const ConfigVector q = NeutralConfiguration(Eigen::Vector3d(0, 0, height), q_leg);
  ASSERT_EQ(ForwardKinematics(model_, data_, q), ModelStatus::kOk);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_NEAR(ContactPointWorld(model_, data_.p_W_foot[leg]).z(), 0.0, 1e-12);
    EXPECT_NEAR(data_.p_W_foot[leg].z(), 0.02, 1e-12);
  }
}

TEST_F(DynamicsTest, RejectsWrongSizes) {
  const ConfigVector q =
      NeutralConfiguration(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, -0.8, 1.6));
  const Eigen::VectorXd short_v = Eigen::VectorXd::Zero(12);
  EXPECT_EQ(ComputeDynamics(model_, data_, q, short_v), ModelStatus::kWrongSize);
  EXPECT_EQ(InverseDynamics(model_, data_, q, VelocityVector::Zero(), short_v),
            ModelStatus::kWrongSize);
  const Eigen::VectorXd wrong_q = Eigen::VectorXd::Zero(18);
  EXPECT_EQ(ComputeBias(model_, data_, wrong_q, VelocityVector::Zero()), ModelStatus::kWrongSize);
}

}  // namespace
}  // namespace tvmpc::model::test
