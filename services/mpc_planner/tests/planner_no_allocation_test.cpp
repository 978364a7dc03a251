// PlannerCore::Step does not allocate once warmed up (a trot cycle and a leap met once), for both planners:
// counting operator new in this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "common/config/yaml_config.hpp"
#include "services/mpc_planner/planner_core.hpp"

namespace {
std::atomic<long> g_allocations{0};
}
[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = g_allocations.load();
  int plans = 0;
  for (int i = 0; i < 30; ++i) {
    Inputs in = Trotting(tick += 13);
    if (i == 10) in.body.valid = false;  // the degraded path too
    core.Step(in, &out);
    plans += out.plan_ready ? 1 : 0;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(plans, 30);
  EXPECT_EQ(core.degraded_count(), 1);
}

INSTANTIATE_TEST_SUITE_P(Planners, NoAllocation, ::testing::Values("tv_mpc", "convex_mpc"));

}  // namespace
}  // namespace tvmpc::planner
