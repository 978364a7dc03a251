// Offline closed-loop tests: the TV-MPC drives the nonlinear SRBM (RK4, forces held over each MPC
// step, MPC re-run every step). Each scenario asserts convergence to the commanded motion and that
// the applied forces never leave the friction pyramids of their feet's planes.
#include <cmath>
#include <cstdio>
#include <utility>

#include <string>

#include <gtest/gtest.h>

#include "common/mpc/heuristics.hpp"
#if __has_include("common/mpc/convex_mpc.hpp")
#include "common/mpc/convex_mpc.hpp"
#define TVMPC_HAVE_CONVEX_MPC 1
#endif
#include "common/mpc/srbm_integrator.hpp"
#include "common/mpc/tests/test_support.hpp"
#include "common/mpc/tv_mpc.hpp"

namespace tvmpc::mpc {
namespace {

using testing::ClosedLoopLog;
using testing::FootholdCommand;
using testing::RollPitchYaw;
using testing::RunClosedLoop;
using testing::TestGait;
using testing::TestGaitSpec;
using testing::TestPattern;

constexpr double kPyramidTolerance = 1e-6;  // [N]

double AngleBetween(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

// Mean of a state component's rate over the log's steps [from, to).
Eigen::Vector3d MeanVelocity(const ClosedLoopLog& log, int from, int to) {
  return (log.state[to].head<3>() - log.state[from].head<3>()) / (log.time[to] - log.time[from]);
}

// Roll and pitch within `tilt` rad and CoM height within 3 cm of `height` on log steps [from, to].
void ExpectLevelAtHeight(const ClosedLoopLog& log, int from, int to, double height, double tilt) {
  for (int i = from; i <= to; ++i) {
    const Eigen::Vector3d rpy = RollPitchYaw(log.state[i].segment<4>(kQuat));
    EXPECT_LT(std::abs(rpy.x()), tilt) << "step " << i;
    EXPECT_LT(std::abs(rpy.y()), tilt) << "step " << i;
    EXPECT_NEAR(log.state[i](2), height, 0.03) << "step " << i;
  }
}

State Standing(const SrbmParams& params, const Eigen::Vector3d& r, const Eigen::Quaterniond& q) {
  return MakeState(params, r, Eigen::Vector3d::Zero(), q, Eigen::Vector3d::Zero());
}

// Every test runs with both QP solvers.
class ClosedLoop : public testing::BothSolvers {};

TEST_P(ClosedLoop, StandRecoversFromAPush) {
  TvMpc mpc{Config()};
  TestGait gait(TestGaitSpec{});
  const Eigen::Vector3d target(0, 0, 0.29);
  State x0 =
      MakeState(mpc.config().body, Eigen::Vector3d(0.03, -0.02, 0.27), Eigen::Vector3d(0.3, 0.2, 0),
                Eigen::Quaterniond(Eigen::AngleAxisd(0.15, Eigen::Vector3d(1, 1, 0).normalized())),
                Eigen::Vector3d(0.5, -0.5, 0.3));
  const ClosedLoopLog log = RunClosedLoop(
      &mpc, &gait, FootholdCommand{}, x0, 80, [&](double, const State&, PlannerInput* in) {
        HoldPoseHeuristic(target, Eigen::Quaterniond::Identity(), mpc.config().horizon,
                          &in->heuristic);
      });
  EXPECT_EQ(log.failures, 0);
  const State& xf = log.state.back();
  std::printf("stand: final position error (%.4f, %.4f, %.4f) m, orientation error %.4f rad\n",
              xf(0) - target(0), xf(1) - target(1), xf(2) - target(2),
              AngleBetween(xf.segment<4>(kQuat), Eigen::Vector4d(1, 0, 0, 0)));
  EXPECT_LT((xf.head<3>() - target).norm(), 0.01);
  EXPECT_LT(AngleBetween(xf.segment<4>(kQuat), Eigen::Vector4d(1, 0, 0, 0)), 0.02);
  EXPECT_LT(xf.segment<3>(kVel).norm(), 0.02);
  EXPECT_LT(log.max_friction_violation_n, kPyramidTolerance);
}

struct TrotResult {
  ClosedLoopLog log;
  int steps;
};

TrotResult RunTrot(Planner* planner, const TvMpcConfig& config, TestGaitSpec spec,
                   const LocomotionCommand& cmd, const TerrainPlane& ground,
                   BodyAlignment alignment, const State& x0, int steps) {
  TestGait gait(spec);
  FootholdCommand fc;
  fc.velocity_world = cmd.velocity_world;
  fc.yaw_rate_rad_s = cmd.yaw_rate_rad_s;
  fc.alignment = alignment;
  const SrbmParams params = config.body;
  TrotResult r;
  r.steps = steps;
  r.log = RunClosedLoop(planner, params, config.horizon, config.dt_s, &gait, fc, x0, steps,
                        [&](double, const State& x, PlannerInput* in) {
                          WalkingHeuristic(params, MeasureSrbm(params, x), cmd, ground,
                                           alignment, config.horizon, config.dt_s, &in->heuristic);
                        });
  return r;
}

TrotResult RunTrot(TvMpc* mpc, TestGaitSpec spec, const LocomotionCommand& cmd,
                   const TerrainPlane& ground, BodyAlignment alignment, const State& x0,
                   int steps) {
  return RunTrot(mpc, mpc->config(), spec, cmd, ground, alignment, x0, steps);
}

TEST_P(ClosedLoop, TrotAtHalfMetrePerSecond) {
  TvMpc mpc{Config()};
  TestGaitSpec spec;
  spec.pattern = TestPattern::kTrot;
  LocomotionCommand cmd;
  cmd.velocity_world = Eigen::Vector3d(0.5, 0, 0);
  const int steps = 120;  // 3.1 s
  const TrotResult r = RunTrot(
      &mpc, spec, cmd, TerrainPlane(), BodyAlignment::kLevel,
      Standing(mpc.config().body, Eigen::Vector3d(0, 0, 0.29), Eigen::Quaterniond::Identity()),
      steps);
  EXPECT_EQ(r.log.failures, 0);
  const Eigen::Vector3d v = MeanVelocity(r.log, steps - 40, steps);
  std::printf("trot 0.5 m/s: mean velocity over last 1.04 s = (%.3f, %.3f, %.3f)\n", v.x(), v.y(),
              v.z());
  EXPECT_NEAR(v.x(), 0.5, 0.05);
  EXPECT_NEAR(v.y(), 0.0, 0.05);
  ExpectLevelAtHeight(r.log, steps - 40, steps, 0.29, 0.08);
  EXPECT_LT(r.log.max_friction_violation_n, kPyramidTolerance);
}

TEST_P(ClosedLoop, TrotAtTwoRadiansPerSecondYawRate) {
  TvMpc mpc{Config()};
  TestGaitSpec spec;
  spec.pattern = TestPattern::kTrot;
  LocomotionCommand cmd;
  cmd.yaw_rate_rad_s = 2.0;
  const int steps = 120;
  const TrotResult r = RunTrot(
      &mpc, spec, cmd, TerrainPlane(), BodyAlignment::kLevel,
      Standing(mpc.config().body, Eigen::Vector3d(0, 0, 0.29), Eigen::Quaterniond::Identity()),
      steps);
  EXPECT_EQ(r.log.failures, 0);
  // Unwrapped yaw over the last 40 steps.
  double yaw_travel = 0;
  for (int i = steps - 40; i < steps; ++i) {
    double d = RollPitchYaw(r.log.state[i + 1].segment<4>(kQuat)).z() -
               RollPitchYaw(r.log.state[i].segment<4>(kQuat)).z();
    d = std::remainder(d, 2 * M_PI);
    yaw_travel += d;
  }
  const double rate = yaw_travel / (r.log.time[steps] - r.log.time[steps - 40]);
  std::printf("trot yaw 2 rad/s: mean yaw rate over last 1.04 s = %.3f rad/s\n", rate);
  EXPECT_NEAR(rate, 2.0, 0.2);
  EXPECT_NEAR(r.log.state.back()(2), 0.29, 0.03);
  EXPECT_LT(r.log.max_friction_violation_n, kPyramidTolerance);
}

TEST_P(ClosedLoop, TrotUpAThirtyDegreeSlopeWithTheBodyAligned) {
  TvMpc mpc{Config()};
  const double slope = 30.0 * M_PI / 180.0;
  const TerrainPlane plane = TerrainPlane::Tilted(0.0, 0.0, -slope);  // rises towards +x
  TestGaitSpec spec;
  spec.pattern = TestPattern::kTrot;
  spec.mu = 0.8;  // tan 30° = 0.58 of the weight must come from friction
  spec.terrain = [plane](const Eigen::Vector3d&, double) { return plane; };
  LocomotionCommand cmd;
  cmd.velocity_world = 0.3 * plane.rotation.col(0);
  const Eigen::Quaterniond q_plane = PlaneAlignedOrientation(plane.normal(), 0, 0, 0);
  const Eigen::Vector3d r0 = plane.point_world + 0.29 * plane.normal();
  const int steps = 120;
  const TrotResult r = RunTrot(&mpc, spec, cmd, plane, BodyAlignment::kPlane,
                               Standing(mpc.config().body, r0, q_plane), steps);
  EXPECT_EQ(r.log.failures, 0);
  const Eigen::Vector3d v = MeanVelocity(r.log, steps - 40, steps);
  std::printf("slope 30 deg: mean velocity along the plane %.3f m/s (cmd 0.3), across %.3f\n",
              v.dot(plane.rotation.col(0)), v.dot(plane.rotation.col(1)));
  EXPECT_NEAR(v.dot(plane.rotation.col(0)), 0.3, 0.05);
  for (int i = steps - 40; i <= steps; ++i) {
    const Eigen::Vector3d rpy = RollPitchYaw(r.log.state[i].segment<4>(kQuat));
    EXPECT_NEAR(rpy.y(), -slope, 0.08);  // body pitched with the plane
    EXPECT_NEAR(plane.normal().dot(r.log.state[i].head<3>() - plane.point_world), 0.29, 0.03);
  }
  EXPECT_LT(r.log.max_friction_violation_n, kPyramidTolerance);
}

TEST_P(ClosedLoop, TrotAlongAVValleySteeperThanFriction) {
  TvMpc mpc{Config()};
  const double side = 30.0 * M_PI / 180.0;
  const double mu = 0.4;
  ASSERT_GT(std::tan(side), mu);  // a single foot could not hold a vertical force
  VTerrain valley;
  valley.sides[0] = TerrainPlane::Tilted(0.0, side, 0.0);   // the y > 0 side
  valley.sides[1] = TerrainPlane::Tilted(0.0, -side, 0.0);  // the y < 0 side
  TestGaitSpec spec;
  spec.pattern = TestPattern::kTrot;
  spec.mu = mu;
  spec.terrain = [valley](const Eigen::Vector3d& p, double) {
    return valley.PlaneAt(p.x(), p.y());
  };
  LocomotionCommand cmd;
  cmd.velocity_world = Eigen::Vector3d(0.3, 0, 0);
  cmd.body_height_m = 0.29;
  const TerrainPlane level_ground;  // body level (eq. 30), height above the valley line
  const int steps = 120;
  const TrotResult r = RunTrot(
      &mpc, spec, cmd, level_ground, BodyAlignment::kLevel,
      Standing(mpc.config().body, Eigen::Vector3d(0, 0, 0.29), Eigen::Quaterniond::Identity()),
      steps);
  EXPECT_EQ(r.log.failures, 0);
  const Eigen::Vector3d v = MeanVelocity(r.log, steps - 40, steps);
  std::printf("V valley (30 deg sides, mu 0.4): mean velocity (%.3f, %.3f, %.3f)\n", v.x(), v.y(),
              v.z());
  EXPECT_NEAR(v.x(), 0.3, 0.05);
  ExpectLevelAtHeight(r.log, steps - 40, steps, 0.29, 0.08);
  // The stance feet really push sideways: a vertical-only force would leave the pyramid.
  double max_lateral_share = 0;
  for (size_t i = 0; i < r.log.force.size(); ++i) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d f = r.log.force[i].segment<3>(3 * leg);
      if (f.z() > 5) max_lateral_share = std::max(max_lateral_share, std::abs(f.y()) / f.z());
    }
  }
  EXPECT_GT(max_lateral_share, 0.1);
  EXPECT_LT(r.log.max_friction_violation_n, kPyramidTolerance);
}

TEST_P(ClosedLoop, LeapOntoAHigherPitchedPlane) {
  TvMpcConfig config = Config();
  config.horizon = 24;
  TvMpc mpc(config);
  const double dt = config.dt_s;
  const double pitch = 20.0 * M_PI / 180.0;
  const TerrainPlane ground;
  TerrainPlane landing = TerrainPlane::Tilted(0.0, 0.0, -pitch);  // rises towards +x
  landing.point_world = Eigen::Vector3d(0.35, 0, 0.2);
  LeapPlan plan;
  plan.start_position = Eigen::Vector3d(0, 0, 0.29);
  plan.target_orientation = PlaneAlignedOrientation(landing.normal(), 0, 0, 0);
  plan.target_position = landing.point_world + 0.29 * landing.normal();
  plan.lift_off_s = 6 * dt;
  plan.landing_s = 20 * dt;
  TestGaitSpec spec;
  spec.pattern = TestPattern::kLeap;
  spec.lift_off_s = plan.lift_off_s;
  spec.landing_s = plan.landing_s;
  spec.leap_target_position = plan.target_position;
  spec.leap_target_orientation = plan.target_orientation;
  spec.terrain = [ground, landing, plan](const Eigen::Vector3d&, double t) {
    return t < plan.landing_s - 1e-9 ? ground : landing;
  };
  TestGait gait(spec);
  const int steps = 60;
  const ClosedLoopLog log =
      RunClosedLoop(&mpc, &gait, FootholdCommand{},
                    Standing(config.body, plan.start_position, plan.start_orientation), steps,
                    [&](double t, const State&, PlannerInput* in) {
                      LeapHeuristic(config.body, plan, t, config.horizon, dt, &in->heuristic);
                      in->restart = t == 0.0;
                    });
  EXPECT_EQ(log.failures, 0);
  const int touchdown = 20;
  const State& x_td = log.state[touchdown];
  const double td_pos_error = (x_td.head<3>() - plan.target_position).norm();
  const double td_angle_error =
      AngleBetween(x_td.segment<4>(kQuat), QuatToVector(plan.target_orientation));
  const State& xf = log.state.back();
  std::printf("leap: touchdown position error (%.3f, %.3f, %.3f)\n",
              x_td(0) - plan.target_position(0), x_td(1) - plan.target_position(1),
              x_td(2) - plan.target_position(2));
  std::printf("leap: touchdown error %.3f m / %.3f rad; final error %.4f m / %.4f rad\n",
              td_pos_error, td_angle_error, (xf.head<3>() - plan.target_position).norm(),
              AngleBetween(xf.segment<4>(kQuat), QuatToVector(plan.target_orientation)));
  EXPECT_LT(td_pos_error, 0.05);
  EXPECT_LT(td_angle_error, 0.087);  // 5°
  EXPECT_LT((xf.head<3>() - plan.target_position).norm(), 0.02);
  EXPECT_LT(AngleBetween(xf.segment<4>(kQuat), QuatToVector(plan.target_orientation)), 0.035);
  // The plan made at the last stance step before lift-off matches what is executed (the paper's
  // Fig. 5).
  double max_prediction_error = 0;
  for (int n = 0; n <= config.horizon && 5 + n < static_cast<int>(log.state.size()); ++n) {
    max_prediction_error = std::max(
        max_prediction_error, (log.predicted[5][n].head<3>() - log.state[5 + n].head<3>()).norm());
  }
  std::printf("leap: predicted vs executed CoM over the horizon from step 5: max %.4f m\n",
              max_prediction_error);
  EXPECT_LT(max_prediction_error, 0.02);
  // Flight really happened: no contact forces between lift-off and landing.
  for (int i = 6; i < 20; ++i) EXPECT_EQ(log.force[i].norm(), 0.0);
  EXPECT_GT(log.state[13](2), 0.29 + 0.1);
  EXPECT_LT(log.max_friction_violation_n, kPyramidTolerance);
}

TEST_P(ClosedLoop, BalancesOnItsSideAtNinetyDegreesRoll) {
  // Body rolled by 90° (the Euler-angle singularity of roll/pitch/yaw-rate models does not exist
  // here); the ground is the plane the body's side faces, i.e. a wall in body coordinates. Feet
  // under the body corners.
  TvMpc mpc{Config()};
  const Eigen::Quaterniond q_side(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d target(0, 0, 0.2);
  TestGaitSpec spec;  // stand on flat ground
  TestGait gait(spec);
  const State x0 = MakeState(
      mpc.config().body, Eigen::Vector3d(0.02, 0.01, 0.19), Eigen::Vector3d(0.1, 0, 0),
      q_side *
          Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.3, 1, 0.5).normalized())),
      Eigen::Vector3d(0.3, 0, 0.2));
  const ClosedLoopLog log = RunClosedLoop(
      &mpc, &gait, FootholdCommand{}, x0, 80, [&](double, const State&, PlannerInput* in) {
        HoldPoseHeuristic(target, q_side, mpc.config().horizon, &in->heuristic);
      });
  EXPECT_EQ(log.failures, 0);
  const State& xf = log.state.back();
  EXPECT_LT((xf.head<3>() - target).norm(), 0.01);
  EXPECT_LT(AngleBetween(xf.segment<4>(kQuat), QuatToVector(q_side)), 0.02);
  EXPECT_NEAR(std::abs(RollPitchYaw(xf.segment<4>(kQuat)).x()), M_PI / 2, 0.02);
  EXPECT_LT(log.max_friction_violation_n, kPyramidTolerance);
}

#ifdef TVMPC_HAVE_CONVEX_MPC
// The same trot scenario with the TV-MPC and with the convex-MPC baseline (same horizon, step,
// body).
std::pair<TrotResult, TrotResult> RunTvAndConvex(
    const TvMpcConfig& config, const TestGaitSpec& spec, const LocomotionCommand& cmd,
    const TerrainPlane& ground, BodyAlignment alignment, const State& x0, int steps) {
  TvMpc tv(config);
  ConvexMpcConfig cc;
  cc.horizon = config.horizon;
  cc.dt_s = config.dt_s;
  cc.body = config.body;
  ConvexMpc convex(cc);
  return {RunTrot(&tv, config, spec, cmd, ground, alignment, x0, steps),
          RunTrot(&convex, config, spec, cmd, ground, alignment, x0, steps)};
}

// The paper's claim against the yaw-only convex MPC of [16], same inputs, same scenario: on a 30°
// slope the baseline's world-z pyramid lets its forces leave the feet's plane pyramids, and its
// small-angle model tracks the plane-aligned body worse.
TEST_P(ClosedLoop, OnThirtyDegreeSlopeTvMpcTracksBetterThanConvexMpc) {
  const double slope = 30.0 * M_PI / 180.0;
  const TerrainPlane plane = TerrainPlane::Tilted(0.0, 0.0, -slope);
  TestGaitSpec spec;
  spec.pattern = TestPattern::kTrot;
  spec.mu = 0.8;
  spec.terrain = [plane](const Eigen::Vector3d&, double) { return plane; };
  LocomotionCommand cmd;
  cmd.velocity_world = 0.3 * plane.rotation.col(0);
  cmd.yaw_rate_rad_s = 1.0;
  const Eigen::Quaterniond q_plane = PlaneAlignedOrientation(plane.normal(), 0, 0, 0);
  const TvMpcConfig config = Config();
  const State x0 = Standing(config.body, plane.point_world + 0.29 * plane.normal(), q_plane);
  const int steps = 80;
  const auto [a, b] = RunTvAndConvex(config, spec, cmd, plane, BodyAlignment::kPlane, x0, steps);
  // RMS orientation error against the plane-aligned heading-following target, and height error.
  auto rms = [&](const ClosedLoopLog& log, double* height_rms) {
    double angle2 = 0;
    double height2 = 0;
    for (int i = steps / 2; i <= steps; ++i) {
      const Eigen::Vector4d q = log.state[i].segment<4>(kQuat);
      const double yaw = HeadingYaw(VectorToQuat(q));
      const Eigen::Quaterniond target = PlaneAlignedOrientation(plane.normal(), yaw, 0, 0);
      angle2 += std::pow(AngleBetween(q, QuatToVector(target)), 2);
      height2 += std::pow(plane.normal().dot(log.state[i].head<3>() - plane.point_world) - 0.29, 2);
    }
    const int n = steps - steps / 2 + 1;
    *height_rms = std::sqrt(height2 / n);
    return std::sqrt(angle2 / n);
  };
  double h_tv = 0;
  double h_cv = 0;
  const double e_tv = rms(a.log, &h_tv);
  const double e_cv = rms(b.log, &h_cv);
  std::printf(
      "slope 30 deg + 1 rad/s: tilt RMS tv_mpc %.4f rad vs convex_mpc %.4f rad; height RMS %.4f vs "
      "%.4f m; plane-pyramid violation %.2g vs %.2g N; failures %d vs %d\n",
      e_tv, e_cv, h_tv, h_cv, a.log.max_friction_violation_n, b.log.max_friction_violation_n,
      a.log.failures, b.log.failures);
  EXPECT_EQ(a.log.failures, 0);
  EXPECT_LT(a.log.max_friction_violation_n, kPyramidTolerance);
  EXPECT_LT(e_tv, e_cv);
  EXPECT_LT(h_tv, h_cv);
}

// High yaw rate on flat ground while walking: the baseline drops the gyroscopic term and holds the
// yaw of the measured state over the horizon, which costs it roll/pitch.
TEST_P(ClosedLoop, AtFourRadiansPerSecondYawRateTvMpcTracksBetterThanConvexMpc) {
  TestGaitSpec spec;
  spec.pattern = TestPattern::kTrot;
  LocomotionCommand cmd;
  cmd.velocity_world = Eigen::Vector3d(0.3, 0, 0);
  cmd.yaw_rate_rad_s = 4.0;
  const TvMpcConfig config = Config();
  const State x0 =
      Standing(config.body, Eigen::Vector3d(0, 0, 0.29), Eigen::Quaterniond::Identity());
  const int steps = 80;
  const auto [a, b] =
      RunTvAndConvex(config, spec, cmd, TerrainPlane(), BodyAlignment::kLevel, x0, steps);
  // RMS of roll/pitch and of the yaw-rate error over the second half.
  auto errors = [&](const ClosedLoopLog& log, double* rate_rms) {
    double tilt2 = 0;
    double rate2 = 0;
    for (int i = steps / 2; i < steps; ++i) {
      const Eigen::Vector3d rpy = RollPitchYaw(log.state[i].segment<4>(kQuat));
      tilt2 += rpy.x() * rpy.x() + rpy.y() * rpy.y();
      const double d =
          std::remainder(RollPitchYaw(log.state[i + 1].segment<4>(kQuat)).z() - rpy.z(), 2 * M_PI);
      rate2 += std::pow(d / config.dt_s - cmd.yaw_rate_rad_s, 2);
    }
    const int n = steps - steps / 2;
    *rate_rms = std::sqrt(rate2 / n);
    return std::sqrt(tilt2 / n);
  };
  double r_tv = 0;
  double r_cv = 0;
  const double t_tv = errors(a.log, &r_tv);
  const double t_cv = errors(b.log, &r_cv);
  std::printf(
      "yaw 4 rad/s + 0.3 m/s: roll/pitch RMS tv_mpc %.4f vs convex_mpc %.4f rad; yaw-rate error "
      "RMS "
      "%.3f vs %.3f rad/s; failures %d vs %d\n",
      t_tv, t_cv, r_tv, r_cv, a.log.failures, b.log.failures);
  EXPECT_EQ(a.log.failures, 0);
  EXPECT_LT(t_tv, t_cv);
  // The per-step yaw rate: the baseline weighs yaw 40x more than roll/pitch and is tighter here
  // (0.001 rad/s); the TV-MPC stays within a few hundredths (0.007 with the L2_z weight of 20; with
  // weight 1 it rippled by 0.09).
  EXPECT_LT(r_tv, 0.05);
}
#endif

INSTANTIATE_TEST_SUITE_P(Solvers, ClosedLoop, testing::kBothSolvers, testing::SolverName);

}  // namespace
}  // namespace tvmpc::mpc
