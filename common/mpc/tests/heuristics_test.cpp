// The reference heuristics (eq. 30–38) and the config loader.
#include "common/mpc/heuristics.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "common/mpc/tests/test_support.hpp"
#include "common/mpc/tv_mpc_config.hpp"

namespace tvmpc::mpc {
namespace {

using testing::RollPitchYaw;

TEST(Heuristics, SlopeAlignedBodyHasThePlanePitchAndTheCommandedYaw) {
  for (double theta : {0.2, -0.5, 0.52}) {
    for (double yaw : {0.0, 0.7, -2.5}) {
      const TerrainPlane plane = TerrainPlane::Tilted(0.0, 0.0, theta);
      // Body parallel to the plane: with yaw 0 the ZYX pitch equals the plane pitch.
      const Eigen::Quaterniond q = PlaneAlignedOrientation(plane.normal(), yaw, 0, 0);
      const Eigen::Vector3d rpy = RollPitchYaw(QuatToVector(q));
      EXPECT_NEAR(rpy.z(), yaw, 1e-12);
      EXPECT_LT((q.toRotationMatrix().col(2) - plane.normal()).norm(), 1e-12);
      if (yaw == 0.0) {
        EXPECT_NEAR(rpy.y(), theta, 1e-12);
        EXPECT_NEAR(rpy.x(), 0.0, 1e-12);
      }
    }
  }
}

TEST(Heuristics, WalkingOnSlopeFollowsPlaneAtCommandedHeight) {
  const SrbmParams params;
  const TerrainPlane plane = TerrainPlane::Tilted(0.0, 0.0, -0.5236);  // rising towards +x by 30°
  MeasuredState now;
  now.position_world = Eigen::Vector3d(0.1, 0.2, 0.5);
  now.orientation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
  LocomotionCommand cmd;
  cmd.velocity_world = Eigen::Vector3d(0.5, 0, 0);
  cmd.yaw_rate_rad_s = 1.0;
  cmd.body_height_m = 0.28;
  Trajectory traj;
  WalkingHeuristic(params, now, cmd, plane, BodyAlignment::kPlane, 10, 0.026, &traj);
  for (int k = 0; k <= 10; ++k) {
    const Eigen::Vector3d r = traj[k].head<3>();
    EXPECT_NEAR(plane.normal().dot(r - plane.point_world), 0.28, 1e-12);
    EXPECT_NEAR(plane.normal().dot(traj[k].segment<3>(kVel)), 0.0, 1e-12);
    const Eigen::Quaterniond q = VectorToQuat(traj[k].segment<4>(kQuat));
    EXPECT_LT((q.toRotationMatrix().col(2) - plane.normal()).norm(), 1e-9);
    EXPECT_NEAR(HeadingYaw(q), 0.3 + 0.026 * k, 1e-9);
    // L2 = m r × ṙ + I ω_cmd: the angular velocity of the heuristic state is the commanded spin.
    EXPECT_LT((AngularVelocityWorld(params, traj[k]) - plane.normal()).norm(), 1e-9);
  }
}

TEST(Heuristics, LeapIsBallisticWithConstantCentroidalMomentumAndLandsOnTarget) {
  const SrbmParams params;
  LeapPlan plan;
  plan.start_position = Eigen::Vector3d(0, 0, 0.29);
  plan.target_position = Eigen::Vector3d(0.4, 0.0, 0.49);
  plan.target_orientation = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY());
  plan.lift_off_s = 0.1;
  plan.landing_s = 0.45;
  const int N = 40;
  const double dt = 0.0125;
  Trajectory traj;
  LeapHeuristic(params, plan, 0.0, N, dt, &traj);
  // Ballistic: r(t_la) = r_f.
  const Eigen::Vector3d v_h = LeapVelocity(params, plan);
  const double T = plan.landing_s - plan.lift_off_s;
  EXPECT_LT(
      (plan.start_position + v_h * T + 0.5 * params.gravity_world * T * T - plan.target_position)
          .norm(),
      1e-12);
  const Eigen::Vector3d L_h = LeapAngularMomentum(params, plan);
  for (int k = 0; k <= N; ++k) {
    const double t = k * dt;
    if (t <= plan.lift_off_s) {
      EXPECT_LT((traj[k].head<3>() - plan.start_position).norm(), 1e-12);
    } else if (t < plan.landing_s) {
      const Eigen::Vector3d L = traj[k].segment<3>(kMom) -
                                params.mass_kg * traj[k].head<3>().cross(traj[k].segment<3>(kVel));
      EXPECT_LT((L - L_h).norm(), 1e-12);  // eq. (37)
      EXPECT_NEAR(traj[k].segment<4>(kQuat).norm(), 1.0, 1e-12);
    } else {
      EXPECT_LT((traj[k].head<3>() - plan.target_position).norm(), 1e-12);
      EXPECT_LT(traj[k].segment<6>(kVel).norm(), 1e-12);
    }
  }
  // L_H turns q_r0 into q_rf at the mid orientation: M(q_mid) L_H ≈ (q_rf − q_r0)/T up to the
  // unit-norm part.
  const Eigen::Vector4d q0 = QuatToVector(plan.start_orientation);
  const Eigen::Vector4d qf = QuatToVector(plan.target_orientation);
  const Eigen::Vector4d qm = (q0 + qf).normalized();
  const Eigen::Matrix3d R = RotationFromQuat(qm);
  const Eigen::Vector4d rate =
      QuaternionRateMatrix(qm) * R * params.inertia_body.inverse() * R.transpose() * L_h;
  EXPECT_LT((rate - (qf - q0) / T).norm(), 0.05 * ((qf - q0) / T).norm());
  EXPECT_GT(std::abs(L_h.y()), 10 * std::abs(L_h.x()));
}

TEST(Heuristics, VTerrainPicksTheHigherPlane) {
  VTerrain v;
  v.sides[0] = TerrainPlane::Tilted(0.0, 0.6, 0.0);  // rises towards −y? (roll about x)
  v.sides[1] = TerrainPlane::Tilted(0.0, -0.6, 0.0);
  for (double y : {-0.3, -0.1, 0.1, 0.3}) {
    const double h = v.HeightAt(0.2, y);
    EXPECT_NEAR(h, std::abs(y) * std::tan(0.6), 1e-12);
    EXPECT_NEAR(v.PlaneAt(0.2, y).HeightAt(0.2, y), h, 1e-12);
  }
}

TEST(TvMpcConfig, LoadsKeysAndRejectsBadValuesWithTheKeyNamed) {
  const TvMpcConfig c = LoadTvMpcConfig(config::Node::FromString(
      "horizon: 16\ndt_s: 0.02\nmass_kg: 10\ninertia_body_kg_m2: [0.1, 0.2, 0.3]\n"
      "weights: {position: [1, 2, 3], force: 2.0e-5}\nreference_blend: 0.25\n"
      "qp_solver: dense_active_set\n",
      "tv_mpc.yaml"));
  EXPECT_EQ(c.horizon, 16);
  EXPECT_EQ(c.qp_solver, QpSolverKind::kDenseActiveSet);
  EXPECT_EQ(ResolvedQpSolver(c), QpSolverKind::kDenseActiveSet);
  // auto: the stage-wise solver from the measured crossover on.
  TvMpcConfig automatic;
  automatic.horizon = kRiccatiCrossoverHorizon;
  EXPECT_EQ(ResolvedQpSolver(automatic), QpSolverKind::kRiccatiIpm);
  automatic.horizon = kRiccatiCrossoverHorizon - 1;
  EXPECT_EQ(ResolvedQpSolver(automatic), QpSolverKind::kDenseActiveSet);
  EXPECT_DOUBLE_EQ(c.dt_s, 0.02);
  EXPECT_DOUBLE_EQ(c.body.inertia_body(2, 2), 0.3);
  EXPECT_DOUBLE_EQ(c.weights.position.y(), 2.0);
  EXPECT_DOUBLE_EQ(c.weights.force, 2e-5);
  EXPECT_DOUBLE_EQ(c.weights.velocity.x(), MpcWeights().velocity.x());  // default kept
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      LoadTvMpcConfig(config::Node::FromString(text, "tv_mpc.yaml"));
      ADD_FAILURE() << "no error for: " << text;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("tv_mpc.yaml"), std::string::npos) << e.what();
    }
  };
  expect_error("horizon: 1\n", "horizon");
  expect_error("friction_mu: 0\n", "friction_mu");
  expect_error("friction_mu: -0.3\n", "friction_mu");
  expect_error("weights: {position: [1, -2, 3]}\n", "position");
  expect_error("weights: {quaternion: [1, 2, 3]}\n", "quaternion");
  expect_error("weights: {force: 0}\n", "force");
  expect_error("reference_blend: 1.5\n", "reference_blend");
  expect_error("inertia_body_kg_m2: [0.1, -0.2, 0.3]\n", "inertia_body_kg_m2");
  expect_error("horizonn: 10\n", "horizonn");
  expect_error("qp_solver: osqp\n", "qp_solver");
  TvMpcConfig bad;
  bad.horizon = kMaxHorizon + 1;
  EXPECT_THROW(ValidateTvMpcConfig(bad), std::invalid_argument);
  bad = TvMpcConfig();
  bad.weights.force = 0;
  EXPECT_THROW(ValidateTvMpcConfig(bad), std::invalid_argument);
}

}  // namespace
}  // namespace tvmpc::mpc
