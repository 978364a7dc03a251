// The per-MPC-update paths of common/gait (schedule building, timing queries, swing evaluation and refresh) do not
// allocate: the counting operator new linked into this test binary (common/service/allocation_counter.hpp).
#include <gtest/gtest.h>

#include <cstdint>

#include "common/gait/footstep_planner.hpp"
#include "common/gait/swing_trajectory.hpp"
#include "common/service/allocation_counter.hpp"

namespace tvmpc::gait {
namespace {

TEST(GaitNoAllocation, ScheduleTimingAndSwing) {
  GaitScheduler scheduler(0.026, GaitType::kTrot);
  ScheduleRequest req;
  req.body.velocity_des_world = Eigen::Vector3d(0.5, 0, 0);
  mpc::HorizonSchedule sched;
  FootPlan plan;
  SwingTrajectory swing;
  Eigen::Vector3d p, v, a;
  const int64_t before = tvmpc::testing::AllocationCount();
  double sum = 0;
  for (int k = 0; k < 100; ++k) {
    req.now_s = 0.026 * k;
    if (k == 30) scheduler.RequestGait(GaitType::kGallop, req.now_s);
    if (k == 60) {
      LeapRequest leap;
      leap.lift_off_time_s = 2.0;
      leap.land_time_s = 2.3;
      scheduler.RequestLeap(leap, req.now_s);
    }
    ASSERT_TRUE(BuildHorizonSchedule(scheduler, FootstepParams{}, req, &sched, &plan));
    swing.Reset(Eigen::Vector3d::Zero(), plan.next_foothold[0], req.now_s, 0.13, 0.06, Eigen::Vector3d::UnitZ());
    swing.UpdateFoothold(plan.next_foothold[1], req.now_s + 0.05);
    swing.Evaluate(req.now_s + 0.07, &p, &v, &a);
    sum += p.x() + scheduler.Timing(2, req.now_s).elapsed_s;
  }
  EXPECT_EQ(tvmpc::testing::AllocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace tvmpc::gait
