// WBC in the simulator (in-process lockstep with sim_bridge's SimCore; trunk state from ground
// truth): stand up from folded, balance stand, push recovery, tracking of commanded height and
// roll/pitch under a stand-in planner, and a planner that dies mid-stand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "services/wbc/tests/sim_loop.hpp"

namespace tvmpc::wbc_service {
namespace {

using testing::SimLoop;

double TiltDeg(const Eigen::Quaterniond& q) {
  return std::acos(std::clamp((q.toRotationMatrix())(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
}

// Angle between the trunk orientation and the balance target (from the core's last command).
double OrientationErrorDeg(const SimLoop& loop, const WbcCore& core) {
  return core.last_wbc_command().body_orientation.angularDistance(loop.truth().quaternion_WB) * 180.0 / M_PI;
}

void StandUp(SimLoop* loop) {
  loop->Command(ControlMode::kStandUp);
  loop->Run(loop->core().config().stand_up.duration_s + 0.5);
  ASSERT_EQ(loop->core().mode(), ControlMode::kStandUp);
  loop->Command(ControlMode::kBalance);
  loop->Tick();
  ASSERT_EQ(loop->core().mode(), ControlMode::kBalance)
      << loop->last_output().refuse_reason << " " << SafetyCauseName(loop->core().last_safety_cause()) << " "
      << wbc::ToString(loop->last_output().wbc_status);
}

TEST(SimBalance, StandUpFromFoldedThenBalanceTenSeconds) {
  SimLoop loop(testing::TestWbcConfig());
  const double z_folded = loop.truth().position_W.z();
  StandUp(&loop);
  EXPECT_GT(loop.truth().position_W.z(), z_folded + 0.1) << "stand up did not raise the trunk";
  loop.Run(2.0);  // settle onto the balance target (slew-limited)
  double worst_pos = 0, worst_ori = 0;
  for (int i = 0; i < 5000; ++i) {  // 10 s
    loop.Tick();
    ASSERT_EQ(loop.core().mode(), ControlMode::kBalance) << SafetyCauseName(loop.core().last_safety_cause());
    worst_pos = std::max(worst_pos, (loop.truth().position_W - loop.core().balance_target_position()).norm());
    worst_ori = std::max(worst_ori, OrientationErrorDeg(loop, loop.core()));
  }
  std::printf("balance 10 s: worst position error %.4f m, worst orientation error %.3f deg, height %.3f m\n",
              worst_pos, worst_ori, loop.truth().position_W.z());
  EXPECT_LT(worst_pos, 0.01);
  EXPECT_LT(worst_ori, 1.0);
  EXPECT_NEAR(loop.truth().position_W.z(), 0.30, 0.01);
  EXPECT_EQ(loop.core().counters().total_safety_trips(), 0u);
}

TEST(SimBalance, RecoversFromLateralPush) {
  SimLoop loop(testing::TestWbcConfig());
  StandUp(&loop);
  loop.Run(2.0);
  const Eigen::Vector3d before = loop.truth().position_W;
  loop.sim().Push(Eigen::Vector3d(0, 30, 0), 0.2);
  double max_dev = 0, max_tilt = 0;
  for (int i = 0; i < 1500; ++i) {  // 3 s
    loop.Tick();
    ASSERT_EQ(loop.core().mode(), ControlMode::kBalance) << SafetyCauseName(loop.core().last_safety_cause());
    max_dev = std::max(max_dev, (loop.truth().position_W - before).norm());
    max_tilt = std::max(max_tilt, TiltDeg(loop.truth().quaternion_WB));
  }
  std::printf("push 30 N x 0.2 s: max deviation %.4f m, max tilt %.2f deg, final error %.4f m\n", max_dev, max_tilt,
              (loop.truth().position_W - loop.core().balance_target_position()).norm());
  EXPECT_GT(max_dev, 0.001) << "the push had no visible effect";
  EXPECT_LT((loop.truth().position_W - loop.core().balance_target_position()).norm(), 0.01);
  EXPECT_LT(OrientationErrorDeg(loop, loop.core()), 1.0);
}

// A stand-in planner publishes constant all-stance plans every MPC period; the commanded height
// and roll/pitch are tracked. Then the planner stops: the WBC follows the last plan for the grace
// time and then goes to damping, reporting plan_stale.
TEST(SimBalance, TracksHeightAndAttitudeWithPlannerThenDampsWhenPlannerDies) {
  SimLoop loop(testing::TestWbcConfig());
  StandUp(&loop);
  const int period = loop.core().config().planner.mpc_period_ticks;
  const double height = 0.25, roll = 0.1, pitch = -0.08;
  loop.Command(ControlMode::kBalance, height, roll, pitch);  // same mode: new targets only
  uint64_t last_plan_tick = 0;
  for (int i = 0; i < 2500; ++i) {  // 5 s with plans
    const uint64_t tick = loop.sim().tick();
    if (tick % static_cast<uint64_t>(period) == 0) {
      const PlanData plan = loop.ConstantStancePlan(tick, loop.truth().position_W, loop.truth().quaternion_WB);
      loop.Tick(&plan);
      last_plan_tick = tick;
    } else {
      loop.Tick();
    }
    ASSERT_EQ(loop.core().mode(), ControlMode::kBalance) << SafetyCauseName(loop.core().last_safety_cause());
  }
  const Eigen::Vector3d rpy = loop.truth().quaternion_WB.toRotationMatrix().eulerAngles(2, 1, 0);
  const double ground = loop.core().balance_target_position().z() - height;
  std::printf("planner stand: height %.4f m (target %.3f), roll %.4f (%.3f), pitch %.4f (%.3f), plans %llu\n",
              loop.truth().position_W.z() - ground, height, rpy(2), roll, rpy(1), pitch,
              static_cast<unsigned long long>(loop.core().counters().plans_received));
  EXPECT_NEAR(loop.truth().position_W.z() - ground, height, 0.01);
  EXPECT_LT(OrientationErrorDeg(loop, loop.core()), 1.0);
  EXPECT_NEAR(rpy(2), roll, 0.02);
  EXPECT_NEAR(rpy(1), pitch, 0.02);
  EXPECT_GT(loop.core().counters().plans_received, 150u);

  // Planner dies.
  int ticks_to_damping = -1;
  for (int i = 0; i < 500; ++i) {
    loop.Tick();
    if (loop.core().mode() == ControlMode::kDamping) {
      ticks_to_damping = static_cast<int>(loop.sim().tick() - 1 - last_plan_tick);
      break;
    }
  }
  const WbcConfig& cfg = loop.core().config();
  const int expected = period + static_cast<int>(std::floor(cfg.planner.grace_s / loop.core().tick_s() + 1e-6)) + 1;
  std::printf("planner lost: damping %d ticks after the last plan (expected %d)\n", ticks_to_damping, expected);
  EXPECT_EQ(ticks_to_damping, expected);
  EXPECT_EQ(loop.core().last_safety_cause(), SafetyCause::kPlanStale);
  EXPECT_GT(loop.core().counters().late_plan_ticks, 0u);
  // Latched: a balance request is refused; passive is accepted.
  loop.Command(ControlMode::kBalance);
  loop.Tick();
  EXPECT_TRUE(loop.last_output().request_refused);
  EXPECT_EQ(loop.core().mode(), ControlMode::kDamping);
  loop.Command(ControlMode::kPassive);
  loop.Tick();
  EXPECT_EQ(loop.core().mode(), ControlMode::kPassive);
}

}  // namespace
}  // namespace tvmpc::wbc_service

namespace tvmpc::wbc_service {
namespace {

// Trot in place under a stand-in planner: every MPC period a plan with the diagonal-pair
// schedule (0.13 s stance / 0.13 s swing), constant trunk reference at the standing pose,
// m g shared by the stance feet, and footholds at the feet's standing positions.
PlanData TrotInPlacePlan(const SimLoop& loop, uint64_t tick, const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q,
                         const std::array<Eigen::Vector3d, 4>& footholds) {
  PlanData plan = loop.ConstantStancePlan(tick, p_W, q);
  const double cycle_s = 10 * plan.dt_s;
  const double mg = loop.core().robot_model().total_mass_kg * 9.81;
  for (int n = 0; n < plan.horizon; ++n) {
    const double t = static_cast<double>(tick) * loop.core().tick_s() + (n + 0.5) * plan.dt_s;
    const bool first_half = std::fmod(t, cycle_s) < 0.5 * cycle_s;
    const std::array<bool, 4> stance{first_half, !first_half, !first_half, first_half};
    plan.stance[static_cast<size_t>(n)] = stance;
    for (int leg = 0; leg < 4; ++leg) {
      plan.force_W[static_cast<size_t>(n)][static_cast<size_t>(leg)] =
          stance[static_cast<size_t>(leg)] ? Eigen::Vector3d(0, 0, mg / 2) : Eigen::Vector3d::Zero();
    }
  }
  for (int leg = 0; leg < 4; ++leg) {
    plan.foothold_W[static_cast<size_t>(leg)] = footholds[static_cast<size_t>(leg)];
    plan.swing_duration_s[static_cast<size_t>(leg)] = 0.5 * cycle_s;
  }
  return plan;
}

// The stand-in plan's forces have no feedback (the real MPC's do), so WBIC is told to trust the
// task accelerations over the plan's forces (floating-base weight 1000 instead of 0.1).
TEST(SimLocomotion, TrotsInPlaceFollowingPlans) {
  WbcConfig cfg = testing::TestWbcConfig();
  cfg.wbc.weight_floating_base = 1000.0;
  SimLoop loop(cfg);
  StandUp(&loop);
  loop.Run(1.0);
  const int period = loop.core().config().planner.mpc_period_ticks;
  const Eigen::Vector3d p0 = loop.truth().position_W;
  const Eigen::Quaterniond q0 = loop.truth().quaternion_WB;
  const std::array<Eigen::Vector3d, 4> footholds = loop.truth().foot_position_W;
  // Plans first (balance with plans), then the locomotion request.
  for (int i = 0; i < 2 * period; ++i) {
    const uint64_t tick = loop.sim().tick();
    if (tick % static_cast<uint64_t>(period) == 0) {
      const PlanData plan = loop.ConstantStancePlan(tick, p0, q0);
      loop.Tick(&plan);
    } else {
      loop.Tick();
    }
  }
  loop.Command(ControlMode::kLocomotion);
  double max_foot_z = 0, max_tilt = 0, min_z = 1, max_xy = 0;
  for (int i = 0; i < 1500; ++i) {  // 3 s
    const uint64_t tick = loop.sim().tick();
    if (tick % static_cast<uint64_t>(period) == 0) {
      const PlanData plan = TrotInPlacePlan(loop, tick, p0, q0, footholds);
      loop.Tick(&plan);
    } else {
      loop.Tick();
    }
    ASSERT_NE(loop.core().mode(), ControlMode::kDamping) << SafetyCauseName(loop.core().last_safety_cause());
    for (const auto& p : loop.truth().foot_position_W) max_foot_z = std::max(max_foot_z, p.z());
    max_tilt = std::max(max_tilt, TiltDeg(loop.truth().quaternion_WB));
    min_z = std::min(min_z, loop.truth().position_W.z());
    max_xy = std::max(max_xy, (loop.truth().position_W - p0).head<2>().norm());
  }
  std::printf("trot in place 3 s: max foot height %.3f m, max tilt %.2f deg, min trunk z %.3f m, max xy drift %.3f m\n",
              max_foot_z, max_tilt, min_z, max_xy);
  EXPECT_EQ(loop.core().mode(), ControlMode::kLocomotion);
  EXPECT_GT(max_foot_z, 0.02 + 0.03) << "feet never lifted";
  EXPECT_LT(max_tilt, 10.0);
  EXPECT_GT(min_z, 0.25);
  EXPECT_LT(max_xy, 0.10);
}

}  // namespace
}  // namespace tvmpc::wbc_service
