// Leg and floating-base kinematics: closed form vs the general chain, IK round trip, foot
// positions/Jacobians/Jdot*v vs central differences (100 seeded random states each).

#include <gtest/gtest.h>

#include "common/model/dynamics.hpp"
#include "common/model/leg_kinematics.hpp"
#include "common/model/tests/model_test_support.hpp"

namespace tvmpc::model::test {
namespace {

constexpr int kSamples = 100;

class KinematicsTest : public ::testing::Test {
 protected:
  const RobotModel model_ = LoadRobotModel(UrdfPath());
  RobotData data_{model_};
};

TEST_F(KinematicsTest, ClosedFormMatchesGeneralChain) {
  RandomState rs(11);
  double worst_p = 0.0, worst_J = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d q =
          M_PI * Eigen::Vector3d(rs.uniform(rs.rng), rs.uniform(rs.rng), rs.uniform(rs.rng));
      Eigen::Vector3d p_cf, p_gen;
      Eigen::Matrix3d J_cf, J_gen;
      ClosedFormFootJacobianHip(model_.legs[leg].geometry, q, &p_cf, &J_cf);
      ASSERT_EQ(LegKinematicsHip(model_, leg, q, &p_gen, &J_gen), ModelStatus::kOk);
      worst_p = std::max(worst_p, (p_cf - p_gen).cwiseAbs().maxCoeff());
      worst_J = std::max(worst_J, (J_cf - J_gen).cwiseAbs().maxCoeff());
      EXPECT_LT((ClosedFormFootPositionHip(model_.legs[leg].geometry, q) - p_cf).norm(), 1e-15);
    }
  }
  EXPECT_LT(worst_p, 1e-14);
  EXPECT_LT(worst_J, 1e-14);
}

TEST_F(KinematicsTest, StandPoseFootUnderHip) {
  // Stand pose (0, -0.8, 1.6): thigh and shank nearly equal, foot ~0.28 m below the hip,
  // knee behind the hip (MIT's joint convention).
  Eigen::Vector3d p;
  ASSERT_EQ(LegKinematicsHip(model_, 1, Eigen::Vector3d(0, -0.8, 1.6), &p, nullptr),
            ModelStatus::kOk);
  EXPECT_NEAR(p.x(), (0.195 - 0.209) * std::sin(0.8), 1e-12);
  EXPECT_NEAR(p.y(), 0.066, 1e-12);
  EXPECT_NEAR(p.z(), -(0.195 + 0.209) * std::cos(0.8), 1e-12);
  Eigen::Vector3d p_B;
  ASSERT_EQ(LegKinematicsBody(model_, 2, Eigen::Vector3d(0, -0.8, 1.6), &p_B, nullptr),
            ModelStatus::kOk);
  EXPECT_NEAR(p_B.x(), -0.19 + p.x(), 1e-12);
  EXPECT_NEAR(p_B.y(), -0.049 - 0.066, 1e-12);
  EXPECT_EQ(LegKinematicsHip(model_, 4, Eigen::Vector3d::Zero(), &p, nullptr),
            ModelStatus::kBadIndex);
}

TEST_F(KinematicsTest, LegJacobianMatchesCentralDifferences) {
  RandomState rs(12);
  const double h = 1e-6;
  for (int i = 0; i < kSamples; ++i) {
    const int leg = i % kNumLegs;
    const Eigen::Vector3d q =
        M_PI * Eigen::Vector3d(rs.uniform(rs.rng), rs.uniform(rs.rng), rs.uniform(rs.rng));
    Eigen::Matrix3d J;
    ASSERT_EQ(LegKinematicsBody(model_, leg, q, nullptr, &J), ModelStatus::kOk);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d qp = q, qm = q, pp, pm;
      qp(k) += h;
      qm(k) -= h;
      LegKinematicsBody(model_, leg, qp, &pp, nullptr);
      LegKinematicsBody(model_, leg, qm, &pm, nullptr);
      EXPECT_LT(((pp - pm) / (2 * h) - J.col(k)).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST_F(KinematicsTest, InverseKinematicsRoundTrip) {
  RandomState rs(13);
  double worst_q = 0.0, worst_p = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const int leg = i % kNumLegs;
    const LegGeometry& g = model_.legs[leg].geometry;
    // MIT's branch: knee in (0, pi), foot below the ab/ad axis (|q1| < pi/2, q2 moderate).
    const Eigen::Vector3d q(0.8 * rs.uniform(rs.rng), -0.8 + 0.7 * rs.uniform(rs.rng),
                            1.4 + 1.2 * rs.uniform(rs.rng));
    const Eigen::Vector3d p = ClosedFormFootPositionHip(g, q);
    Eigen::Vector3d q_ik;
    ASSERT_EQ(ClosedFormLegIk(g, p, &q_ik), IkStatus::kOk) << q.transpose();
    worst_q = std::max(worst_q, (q_ik - q).cwiseAbs().maxCoeff());
    worst_p = std::max(worst_p, (ClosedFormFootPositionHip(g, q_ik) - p).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_q, 1e-10);
  EXPECT_LT(worst_p, 1e-12);
}

TEST_F(KinematicsTest, InverseKinematicsReportsOutOfReach) {
  const LegGeometry& g = model_.legs[0].geometry;
  Eigen::Vector3d q;
  EXPECT_EQ(ClosedFormLegIk(g, Eigen::Vector3d(0.0, -0.066, -0.5), &q), IkStatus::kOutOfReach);
  // Nearest solution: fully stretched leg pointing at the target.
  EXPECT_NEAR(q(2), 0.0, 1e-9);
  EXPECT_NEAR(ClosedFormFootPositionHip(g, q).z(), -(0.209 + 0.195), 1e-9);
  LegGeometry bent = g;
  bent.closed_form_exact = false;
  EXPECT_EQ(ClosedFormLegIk(bent, Eigen::Vector3d(0, 0, -0.3), &q), IkStatus::kNoClosedForm);
}

TEST_F(KinematicsTest, WorldFootPositionsAgreeWithLegKinematics) {
  RandomState rs(14);
  for (int i = 0; i < kSamples; ++i) {
    const ConfigVector q = rs.Config();
    ASSERT_EQ(ForwardKinematics(model_, data_, q), ModelStatus::kOk);
    Eigen::Matrix3d R;
    ASSERT_TRUE(BaseRotation(q, &R));
    for (int leg = 0; leg < kNumLegs; ++leg) {
      Eigen::Vector3d p_B;
      LegKinematicsBody(model_, leg, q.segment<3>(kQJoints + 3 * leg), &p_B, nullptr);
      EXPECT_LT((data_.p_W_foot[leg] - (q.head<3>() + R * p_B)).norm(), 1e-14);
    }
  }
}

// The shank's angular Jacobian against central differences of its FK rotation, and the rolling-contact
// point's Jacobian against central differences of a shank-fixed point (seeded, 1e-8 tolerance).
TEST_F(KinematicsTest, ShankAngularAndContactPointJacobiansMatchCentralDifferences) {
  RandomState rs(16);
  const double h = 1e-6;
  double worst_w = 0.0, worst_c = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const int leg = i % kNumLegs;
    const ConfigVector q = rs.Config();
    const Eigen::Vector3d q_leg = q.segment<3>(kQJoints + 3 * leg);
    const int shank = BodyIndex(leg, 2);
    auto shank_rotation_B = [&](const ConfigVector& qq) {
      ForwardKinematics(model_, data_, qq);
      return Eigen::Matrix3d(data_.R_W_body[0].transpose() * data_.R_W_body[shank]);
    };
    const Eigen::Matrix3d R0 = shank_rotation_B(q);
    const Eigen::Vector3d n_B = Eigen::Vector3d(rs.uniform(rs.rng), rs.uniform(rs.rng), 1.0).normalized();
    Eigen::Matrix3d Jw, Jc;
    Eigen::Vector3d p_c, p_centre;
    ASSERT_EQ(LegShankAngularJacobianBody(model_, leg, q_leg, &Jw), ModelStatus::kOk);
    ASSERT_EQ(LegContactPointBody(model_, leg, q_leg, n_B, &p_c, &Jc), ModelStatus::kOk);
    LegKinematicsBody(model_, leg, q_leg, &p_centre, nullptr);
    EXPECT_LT((p_c - (p_centre - model_.foot_radius_m * n_B)).norm(), 1e-14);
    const Eigen::Vector3d d_shank = R0.transpose() * (p_c - p_centre);  // fixed in the shank
    for (int k = 0; k < 3; ++k) {
      ConfigVector qp = q, qm = q;
      qp(kQJoints + 3 * leg + k) += h;
      qm(kQJoints + 3 * leg + k) -= h;
      const Eigen::Matrix3d Rp = shank_rotation_B(qp), Rm = shank_rotation_B(qm);
      const Eigen::Matrix3d W = (Rp - Rm) / (2 * h) * R0.transpose();  // [omega]x per unit rate
      const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
      worst_w = std::max(worst_w, (w - Jw.col(k)).cwiseAbs().maxCoeff());
      Eigen::Vector3d pp, pm;
      LegKinematicsBody(model_, leg, qp.segment<3>(kQJoints + 3 * leg), &pp, nullptr);
      LegKinematicsBody(model_, leg, qm.segment<3>(kQJoints + 3 * leg), &pm, nullptr);
      const Eigen::Vector3d xp = pp + Rp * d_shank, xm = pm + Rm * d_shank;
      worst_c = std::max(worst_c, ((xp - xm) / (2 * h) - Jc.col(k)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst_w, 1e-8);
  EXPECT_LT(worst_c, 1e-8);
  Eigen::Matrix3d J;
  EXPECT_EQ(LegShankAngularJacobianBody(model_, 4, Eigen::Vector3d::Zero(), &J), ModelStatus::kBadIndex);
  EXPECT_EQ(LegContactPointBody(model_, -1, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), nullptr, &J),
            ModelStatus::kBadIndex);
}

TEST_F(KinematicsTest, FootJacobiansMatchCentralDifferences) {
  RandomState rs(15);
  const double h = 1e-6;
  double worst = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const ConfigVector q = rs.Config();
    const VelocityVector v = rs.Velocity();
    ASSERT_EQ(ComputeFootJacobians(model_, data_, q, v), ModelStatus::kOk);
    const auto J = data_.J_W_foot;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_LT((J[leg] * v - data_.v_W_foot[leg]).norm(), 1e-12);
    }
    RobotData plus(model_), minus(model_);
    for (int k = 0; k < kNv; ++k) {
      ForwardKinematics(model_, plus, Perturb(q, k, h));
      ForwardKinematics(model_, minus, Perturb(q, k, -h));
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Eigen::Vector3d fd = (plus.p_W_foot[leg] - minus.p_W_foot[leg]) / (2 * h);
        worst = std::max(worst, (fd - J[leg].col(k)).cwiseAbs().maxCoeff());
      }
    }
  }
  EXPECT_LT(worst, 1e-8);
}

// The shank's material point at the contact (one radius along -n below the centre), moved with the perturbed
// configuration: its velocity Jacobian by central differences, for a tilted ground normal.
TEST_F(KinematicsTest, ContactPointJacobianMatchesCentralDifferences) {
  RandomState rs(16);
  const double h = 1e-6;
  const Eigen::Vector3d n = Eigen::Vector3d(-0.3, -0.3, 0.906).normalized();
  double worst = 0.0, worst_lever = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const ConfigVector q = rs.Config();
    ASSERT_EQ(ComputeFootJacobians(model_, data_, q, rs.Velocity()), ModelStatus::kOk);
    RobotData plus(model_), minus(model_);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      FootJacobian J;
      ContactPointJacobian(model_, data_, leg, n, &J);
      const int shank = model_.legs[leg].bodies[2];
      // The point in shank coordinates at q: it moves with the shank under the perturbation.
      const Eigen::Vector3d p_shank = data_.R_W_body[shank].transpose() *
                                      (ContactPointWorld(model_, data_.p_W_foot[leg], n) - data_.p_W_body[shank]);
      for (int k = 0; k < kNv; ++k) {
        ForwardKinematics(model_, plus, Perturb(q, k, h));
        ForwardKinematics(model_, minus, Perturb(q, k, -h));
        const Eigen::Vector3d fd = ((plus.p_W_body[shank] + plus.R_W_body[shank] * p_shank) -
                                    (minus.p_W_body[shank] + minus.R_W_body[shank] * p_shank)) / (2 * h);
        worst = std::max(worst, (fd - J.col(k)).cwiseAbs().maxCoeff());
      }
      // Not the centre's Jacobian: the joint columns differ by axis x (-r n).
      worst_lever = std::max(worst_lever, (J - data_.J_W_foot[leg]).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-8);
  EXPECT_GT(worst_lever, 0.5 * model_.foot_radius_m);
}

TEST_F(KinematicsTest, JdotVMatchesFiniteDifferences) {
  // Along q(t) = q (+) v t with constant v: d/dt (J v) = Jdot v.
  RandomState rs(16);
  const double h = 1e-5;
  double worst = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const ConfigVector q = rs.Config();
    const VelocityVector v = rs.Velocity();
    ASSERT_EQ(ComputeFootJacobians(model_, data_, q, v), ModelStatus::kOk);
    ConfigVector qp, qm;
    IntegrateConfiguration(q, v, h, qp);
    IntegrateConfiguration(q, v, -h, qm);
    RobotData plus(model_), minus(model_);
    ForwardKinematics(model_, plus, qp, v);
    ForwardKinematics(model_, minus, qm, v);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d fd = (plus.v_W_foot[leg] - minus.v_W_foot[leg]) / (2 * h);
      worst = std::max(worst, RelativeError(fd, data_.Jdot_v_W_foot[leg]));
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST_F(KinematicsTest, IntegrationMatchesClosedFormRotation) {
  ConfigVector q = NeutralConfiguration(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, -0.8, 1.6));
  VelocityVector v = VelocityVector::Zero();
  v(kVBaseLinear) = 0.5;
  v(kVBaseAngular + 2) = 2.0;  // yaw rate
  ConfigVector out;
  ASSERT_EQ(IntegrateConfiguration(q, v, 0.25, out), ModelStatus::kOk);
  EXPECT_NEAR(out(0), 0.125, 1e-15);
  EXPECT_NEAR(out(kQBaseQuaternion), std::cos(0.25), 1e-15);
  EXPECT_NEAR(out(kQBaseQuaternion + 3), std::sin(0.25), 1e-15);
  Eigen::VectorXd short_q(5);
  EXPECT_EQ(IntegrateConfiguration(short_q, v, 0.1, out), ModelStatus::kWrongSize);
  q(kQBaseQuaternion) = 5.0;
  EXPECT_EQ(IntegrateConfiguration(q, v, 0.1, out), ModelStatus::kBadQuaternion);
  EXPECT_EQ(ForwardKinematics(model_, data_, q), ModelStatus::kBadQuaternion);
  EXPECT_EQ(ForwardKinematics(model_, data_, short_q), ModelStatus::kWrongSize);
}

}  // namespace
}  // namespace tvmpc::model::test
