// PlannerCore::Step does not allocate once warmed up (a trot cycle and a leap met once), for both planners:
// the counting operator new linked into this test binary (common/service/allocation_counter.hpp).
#include <gtest/gtest.h>

#include <cstdint>

#include "common/config/yaml_config.hpp"
#include "common/service/allocation_counter.hpp"
#include "services/mpc_planner/planner_core.hpp"

namespace tvmpc::planner {
namespace {

Inputs Trotting(std::uint64_t tick) {
  Inputs in;
  in.tick = tick;
  in.body.valid = true;
  in.body.stamp_ns = tick;
  in.body.state.position_world = Eigen::Vector3d(0, 0, 0.29);
  const double x[4] = {0.19, 0.19, -0.19, -0.19}, y[4] = {-0.11, 0.11, -0.11, 0.11};
  for (int leg = 0; leg < 4; ++leg) in.body.foot_position_world[static_cast<size_t>(leg)] = Eigen::Vector3d(x[leg], y[leg], 0);
  in.command.valid = true;
  in.command.mode = CommandMode::kLocomotion;
  in.command.gait = gait::GaitType::kTrot;
  in.command.velocity_body = Eigen::Vector3d(0.3, 0, 0);
  return in;
}

class NoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(NoAllocation, StepAfterWarmUp) {
  PlannerCore core(LoadPlannerConfig(config::Node::FromString(
      "planner: " + GetParam() + "\nhorizon: 10\nmpc_period_ticks: 13\nlate_solve_ms: 10000\n", "test.yaml")));
  Outputs out;
  std::uint64_t tick = 0;
  for (int i = 0; i < 30; ++i) core.Step(Trotting(tick += 13), &out);  // stand → trot transition, trot cycles
  const int64_t before = tvmpc::testing::AllocationCount();
  int plans = 0;
  for (int i = 0; i < 30; ++i) {
    Inputs in = Trotting(tick += 13);
    if (i == 10) in.body.valid = false;  // the degraded path too
    core.Step(in, &out);
    plans += out.plan_ready ? 1 : 0;
  }
  EXPECT_EQ(tvmpc::testing::AllocationCount() - before, 0);
  EXPECT_EQ(plans, 30);
  EXPECT_EQ(core.degraded_count(), 1);
}

INSTANTIATE_TEST_SUITE_P(Planners, NoAllocation, ::testing::Values("tv_mpc", "convex_mpc"));

}  // namespace
}  // namespace tvmpc::planner
