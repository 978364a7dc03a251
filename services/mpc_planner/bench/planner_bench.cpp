// Timing of one planner update (schedule + heuristic + MPC solve) for both planners, trotting at 0.5 m/s, and of
// the gait part alone. Figures only; nothing is asserted.
#include <benchmark/benchmark.h>

#include "common/config/yaml_config.hpp"
#include "services/mpc_planner/planner_config.hpp"
#include "services/mpc_planner/planner_core.hpp"

namespace tvmpc::planner {
namespace {

PlannerConfig Config(const std::string& planner) {
  return LoadPlannerConfig(config::Node::FromString(
      "planner: " + planner + "\nhorizon: 10\nmpc_period_ticks: 13\nlate_solve_ms: 1000\n", "bench"));
}

Inputs Trotting(std::uint64_t tick) {
  Inputs in;
  in.tick = tick;
  in.body.valid = true;
  in.body.state.position_world = Eigen::Vector3d(0.5 * tick / 500.0, 0, 0.29);
  in.body.state.velocity_world = Eigen::Vector3d(0.5, 0, 0);
  const double x[4] = {0.19, 0.19, -0.19, -0.19}, y[4] = {-0.11, 0.11, -0.11, 0.11};
  for (int leg = 0; leg < 4; ++leg) {
    in.body.foot_position_world[static_cast<size_t>(leg)] = in.body.state.position_world + Eigen::Vector3d(x[leg], y[leg], -0.29);
  }
  in.command.valid = true;
  in.command.mode = CommandMode::kLocomotion;
  in.command.gait = gait::GaitType::kTrot;
  in.command.velocity_body = Eigen::Vector3d(0.5, 0, 0);
  return in;
}

void BM_PlannerStep(benchmark::State& state, const std::string& planner) {
  PlannerCore core(Config(planner));
  Outputs out;
  std::uint64_t tick = 0;
  for (auto _ : state) {
    tick += 13;
    core.Step(Trotting(tick), &out);
    benchmark::DoNotOptimize(out.plan.forces[0]);
  }
  state.counters["solve_us"] = out.plan.solve_time_us;
  state.counters["qp_iterations"] = out.plan.iterations;
  state.counters["degraded"] = core.degraded_count();
}
BENCHMARK_CAPTURE(BM_PlannerStep, tv_mpc, std::string("tv_mpc"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PlannerStep, convex_mpc, std::string("convex_mpc"))->Unit(benchmark::kMicrosecond);

void BM_GaitSchedule(benchmark::State& state) {
  gait::GaitScheduler scheduler(0.026, gait::GaitType::kGallop);
  gait::ScheduleRequest request;
  request.body.velocity_des_world = Eigen::Vector3d(0.5, 0, 0);
  mpc::HorizonSchedule schedule;
  gait::FootPlan plan;
  double t = 0;
  for (auto _ : state) {
    request.now_s = t += 0.026;
    gait::BuildHorizonSchedule(scheduler, gait::FootstepParams{}, request, &schedule, &plan);
    benchmark::DoNotOptimize(schedule.foot_position_world[9][3]);
  }
}
BENCHMARK(BM_GaitSchedule)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace tvmpc::planner

BENCHMARK_MAIN();
