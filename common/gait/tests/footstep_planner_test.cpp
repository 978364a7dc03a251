// Footstep heuristic against hand-computed numbers, clamping, plane projection and the horizon schedule.
#include <gtest/gtest.h>

#include <cmath>

#include "common/gait/footstep_planner.hpp"

namespace tvmpc::gait {
namespace {

constexpr double kDt = 0.026;

BodyMotion HandExampleBody() {
  BodyMotion b;
  b.position_world = Eigen::Vector3d(1.0, 2.0, 0.3);
  b.yaw_rad = 0.5;
  b.velocity_world = Eigen::Vector3d(0.5, 0.1, 0.0);
  b.velocity_des_world = Eigen::Vector3d(0.6, 0.0, 0.0);
  b.yaw_rate_des_radps = 0.4;
  return b;
}

TEST(Footstep, MatchesHandComputedNumbers) {
  // FL: hip (0.19, 0.049) + (0, 0.065) = (0.19, 0.114), rotated by 0.5 + 0.5·0.4·0.13 = 0.526 rad;
  // + v_des·0.1 = (0.06, 0); correction (0.0325 − 0.003 + 0.0152905·0.04, 0.0065 + 0.003 − 0.0152905·0.2).
  const TerrainPlane flat;
  const Eigen::Vector3d p = ComputeFoothold(FootstepParams{}, 1, HandExampleBody(), 0.1, 0.13, flat);
  EXPECT_NEAR(p.x(), 1.1971909561661043, 1e-12);
  EXPECT_NEAR(p.y(), 2.2004264725673064, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
  // FR mirrors the lateral offset: at zero yaw and zero motion it sits at hip + (0, −0.065).
  BodyMotion still;
  still.position_world = Eigen::Vector3d(0, 0, 0.29);
  const Eigen::Vector3d fr = ComputeFoothold(FootstepParams{}, 0, still, 0.1, 0.13, flat);
  EXPECT_NEAR(fr.x(), 0.19, 1e-12);
  EXPECT_NEAR(fr.y(), -0.049 - 0.065, 1e-12);
}

TEST(Footstep, CorrectionIsClampedPerAxis) {
  BodyMotion fast;
  fast.position_world = Eigen::Vector3d(0, 0, 0.29);
  fast.velocity_world = Eigen::Vector3d(5.0, -0.2, 0.0);  // x: 0.5 + 0.15 = 0.65 → 0.3; y: −0.02 − 0.006 unclamped
  const TerrainPlane flat;
  const Eigen::Vector3d p = ComputeFoothold(FootstepParams{}, 3, fast, 0.0, 0.2, flat);
  EXPECT_NEAR(p.x(), -0.19 + 0.3, 1e-12);
  EXPECT_NEAR(p.y(), 0.049 + 0.065 - 0.02 - 0.006, 1e-12);
  fast.velocity_world = Eigen::Vector3d(-5.0, 5.0, 0.0);
  const Eigen::Vector3d q = ComputeFoothold(FootstepParams{}, 3, fast, 0.0, 0.2, flat);
  EXPECT_NEAR(q.x(), -0.19 - 0.3, 1e-12);
  EXPECT_NEAR(q.y(), 0.049 + 0.065 + 0.3, 1e-12);
}

TEST(Footstep, ProjectedOntoTheFootsPlane) {
  const double theta = 0.3;
  TerrainPlane slope;
  slope.point_world = Eigen::Vector3d(0.5, 0.0, 0.1);
  slope.normal_world = Eigen::Vector3d(-std::sin(theta), 0.0, std::cos(theta));
  BodyMotion body = HandExampleBody();
  body.position_world.z() = 0.1 + std::tan(theta) * (1.0 - 0.5) + 0.3;  // 0.3 above the slope under the body
  const Eigen::Vector3d p = ComputeFoothold(FootstepParams{}, 1, body, 0.1, 0.13, slope);
  EXPECT_NEAR(p.x(), 1.1971909561661043, 1e-12) << "horizontal placement unchanged by the plane";
  EXPECT_NEAR(p.y(), 2.2004264725673064, 1e-12);
  EXPECT_NEAR(p.z(), 0.1 + std::tan(theta) * (p.x() - 0.5), 1e-12);
  EXPECT_NEAR(DistanceAbovePlane(slope, p), 0.0, 1e-12);
}

TEST(HorizonSchedule, TrotContactsAndFootPositions) {
  GaitScheduler scheduler(kDt, GaitType::kTrot);
  ScheduleRequest req;
  req.now_s = 2 * kDt;
  req.horizon = 10;
  req.dt_s = kDt;
  req.body = HandExampleBody();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    req.foot_position_world[static_cast<size_t>(leg)] = Eigen::Vector3d(leg * 0.1, 1.0, 0.0);
    req.planes[static_cast<size_t>(leg)].mu = 0.5 + 0.1 * leg;
  }
  req.fz_max_n = 111;
  mpc::HorizonSchedule sched;
  FootPlan plan;
  ASSERT_TRUE(BuildHorizonSchedule(scheduler, FootstepParams{}, req, &sched, &plan));
  EXPECT_EQ(sched.horizon, 10);
  // FR (offset 0): stance in segments 2..4, swing 5..9, stance 10..11 (steps 0..2 / 3..7 / 8..9).
  for (int n = 0; n < 10; ++n) {
    const auto s = static_cast<size_t>(n);
    EXPECT_EQ(sched.in_contact[s][0], n <= 2 || n >= 8) << n;
    EXPECT_EQ(sched.in_contact[s][1], n >= 3 && n <= 7) << n;  // FL (offset 5)
    EXPECT_EQ(sched.in_contact[s][3], sched.in_contact[s][0]);
    EXPECT_EQ(sched.in_contact[s][2], sched.in_contact[s][1]);
    EXPECT_DOUBLE_EQ(sched.mu[s][2], 0.7);
    EXPECT_DOUBLE_EQ(sched.fz_max_n[s][1], 111);
    EXPECT_NEAR((sched.plane_rotation[s][0] - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  }
  // Stance feet stay where they are measured.
  EXPECT_EQ(sched.foot_position_world[0][0], req.foot_position_world[0]);
  EXPECT_EQ(sched.foot_position_world[2][0], req.foot_position_world[0]);
  // FR lands at t = 10 dt: 8 dt from now, followed by a 5 dt stance.
  const Eigen::Vector3d fr_td = ComputeFoothold(FootstepParams{}, 0, req.body, 8 * kDt, 5 * kDt, req.planes[0]);
  EXPECT_NEAR((sched.foot_position_world[8][0] - fr_td).norm(), 0.0, 1e-12);
  EXPECT_NEAR((sched.foot_position_world[9][0] - fr_td).norm(), 0.0, 1e-12);
  // FL is in swing now and lands at 5 dt, 3 dt from now.
  const Eigen::Vector3d fl_td = ComputeFoothold(FootstepParams{}, 1, req.body, 3 * kDt, 5 * kDt, req.planes[1]);
  EXPECT_NEAR((sched.foot_position_world[3][1] - fl_td).norm(), 0.0, 1e-12);
  EXPECT_NEAR((plan.next_foothold[1] - fl_td).norm(), 0.0, 1e-12);
  EXPECT_NEAR(plan.next_touchdown_s[1], 5 * kDt, 1e-9);
  EXPECT_NEAR(plan.next_lift_off_s[0], 5 * kDt, 1e-9);
  EXPECT_NEAR(plan.next_touchdown_s[0], 10 * kDt, 1e-9);
  EXPECT_NEAR((plan.next_foothold[0] - fr_td).norm(), 0.0, 1e-12);
  EXPECT_FALSE(plan.timing[1].in_stance);
  EXPECT_NEAR(plan.timing[1].remaining_s, 3 * kDt, 1e-9);
}

TEST(HorizonSchedule, StandKeepsFeetAndRejectsBadHorizon) {
  GaitScheduler scheduler(kDt, GaitType::kStand);
  ScheduleRequest req;
  req.horizon = 4;
  for (int leg = 0; leg < kNumLegs; ++leg) req.foot_position_world[static_cast<size_t>(leg)] = Eigen::Vector3d(leg, 0, 0);
  mpc::HorizonSchedule sched;
  FootPlan plan;
  ASSERT_TRUE(BuildHorizonSchedule(scheduler, FootstepParams{}, req, &sched, &plan));
  for (int n = 0; n < 4; ++n) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      EXPECT_TRUE(sched.in_contact[static_cast<size_t>(n)][static_cast<size_t>(leg)]);
      EXPECT_EQ(sched.foot_position_world[static_cast<size_t>(n)][static_cast<size_t>(leg)],
                req.foot_position_world[static_cast<size_t>(leg)]);
    }
  }
  EXPECT_TRUE(std::isinf(plan.next_touchdown_s[0]));
  req.horizon = 1;
  EXPECT_FALSE(BuildHorizonSchedule(scheduler, FootstepParams{}, req, &sched, &plan));
  req.horizon = mpc::kMaxHorizon + 1;
  EXPECT_FALSE(BuildHorizonSchedule(scheduler, FootstepParams{}, req, &sched, &plan));
}

// Landing footholds: each hip of the target pose projected along the plane normal onto the landing plane.
TEST(LeapLanding, FootholdsLieOnThePlaneBelowTheTargetHips) {
  TerrainPlane platform;
  platform.point_world = Eigen::Vector3d(0.5, 0.0, 0.2);
  platform.normal_world = Eigen::Vector3d(-std::sin(0.35), 0.0, std::cos(0.35));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(-0.35, Eigen::Vector3d::UnitY()));  // body parallel to the plane
  const Eigen::Vector3d target = platform.point_world + 0.29 * platform.normal_world;
  FootstepParams params;
  const auto feet = LandingFootholds(params, target, q, platform);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    EXPECT_NEAR(DistanceAbovePlane(platform, feet[l]), 0.0, 1e-12) << leg;
    // Body parallel to the plane: the foot is the hip moved 0.29 m along −n, i.e. the point target + R hip.
    const double outward = leg % 2 == 0 ? -1.0 : 1.0;
    const Eigen::Vector3d expected =
        platform.point_world + q * (params.hip_offsets_body[l] + Eigen::Vector3d(0, outward * params.lateral_offset_m, 0));
    EXPECT_LT((feet[l] - expected).norm(), 1e-12) << leg;
  }
}

// A leap's touchdown uses the landing footholds and the landing plane (R_pl, mu) from that step on; the stance
// before lift-off keeps the measured feet on the take-off plane.
TEST(LeapLanding, ScheduleSwitchesToTheLandingFootholdsAndPlane) {
  GaitScheduler scheduler(kDt, GaitType::kStand);
  LeapRequest leap;
  leap.lift_off_time_s = 4 * kDt;
  leap.land_time_s = 10 * kDt;
  leap.landing_stance_s = 0.3;
  leap.next_gait = GaitType::kStand;
  ASSERT_TRUE(scheduler.RequestLeap(leap, 0.0));
  ScheduleRequest req;
  req.horizon = 16;
  for (int leg = 0; leg < kNumLegs; ++leg) req.foot_position_world[static_cast<size_t>(leg)] = Eigen::Vector3d(0.1 * leg, 0, 0);
  for (auto& p : req.planes) p.mu = 0.8;
  req.landing.active = true;
  req.landing.land_time_s = leap.land_time_s;
  req.landing.plane.point_world = Eigen::Vector3d(0.5, 0, 0.2);
  req.landing.plane.normal_world = Eigen::Vector3d(-0.342020, 0, 0.939693);
  req.landing.plane.mu = 0.5;
  for (int leg = 0; leg < kNumLegs; ++leg) req.landing.footholds[static_cast<size_t>(leg)] = Eigen::Vector3d(1.0 + leg, 2, 3);
  mpc::HorizonSchedule sched;
  FootPlan plan;
  ASSERT_TRUE(BuildHorizonSchedule(scheduler, FootstepParams{}, req, &sched, &plan));
  const Eigen::Matrix3d r_landing = PlaneRotation(req.landing.plane.normal_world);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    EXPECT_EQ(plan.next_foothold[l], req.landing.footholds[l]) << leg;
    for (int n = 0; n < req.horizon; ++n) {
      const auto k = static_cast<size_t>(n);
      if (n < 4) {  // hold
        EXPECT_TRUE(sched.in_contact[k][l]);
        EXPECT_EQ(sched.foot_position_world[k][l], req.foot_position_world[l]);
        EXPECT_DOUBLE_EQ(sched.mu[k][l], 0.8);
      } else if (n < 10) {  // flight
        EXPECT_FALSE(sched.in_contact[k][l]) << n;
      } else {  // landed
        EXPECT_TRUE(sched.in_contact[k][l]) << n;
        EXPECT_EQ(sched.foot_position_world[k][l], req.landing.footholds[l]);
        EXPECT_LT((sched.plane_rotation[k][l] - r_landing).norm(), 1e-12);
        EXPECT_DOUBLE_EQ(sched.mu[k][l], 0.5);
      }
    }
  }
}

}  // namespace
}  // namespace tvmpc::gait
