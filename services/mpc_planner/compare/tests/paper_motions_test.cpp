// The time-varying MPC performs each of the paper's motions on the nonlinear SRBM (offline, services/mpc_planner/
// compare): no fall, the applied forces never leave the plane-frame friction pyramids, the goal is reached, and the
// tracking errors stay within the bounds stated per scenario below (measured values are in docs/results.md). The
// convex baseline is run by planner_compare only; nothing is asserted about it here.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "services/mpc_planner/compare/closed_loop.hpp"
#include "services/mpc_planner/compare/scenario.hpp"
#include "services/mpc_planner/planner_config.hpp"

namespace tvmpc::planner::compare {
namespace {

struct ErrorBounds {
  double rms_position_m;
  double rms_orientation_rad;
};

PlannerConfig Config() { return LoadPlannerConfigFile(std::string(TVMPC_SOURCE_DIR) + "/configs/mpc_planner.yaml"); }

TEST(PaperMotions, TvMpcSucceedsOnEveryScenario) {
  // RMS bounds over each scenario's evaluation window: a few times the values measured with the planner config of
  // the repo (docs/results.md), with floors of 2 mm and 5 mrad. The plant is the planners' own SRBM, so errors are
  // small except where the reference itself is not feasible (the leap's hold and flight) or changes faster than
  // the iteration follows (the ±30° roll ramps: the command enters through the horizon's tail, eq. 19).
  const std::map<std::string, ErrorBounds> bounds = {
      {"slope25_up", {0.002, 0.005}},       {"slope25_across", {0.002, 0.005}}, {"slope25_down", {0.002, 0.006}},
      {"v_valley35", {0.003, 0.012}},       {"leap_platform", {0.04, 0.02}},    {"turn_4radps", {0.002, 0.005}},
      {"roll_oscillation", {0.002, 0.005}}, {"walk_roll30", {0.003, 0.25}},     {"balance_roll90", {0.002, 0.005}},
  };
  const PlannerConfig base = Config();
  const auto scenarios = PaperScenarios();
  ASSERT_EQ(scenarios.size(), bounds.size());
  for (const Scenario& s : scenarios) {
    SCOPED_TRACE(s.name);
    const ScenarioRun run = RunScenario(s, base, PlannerChoice::kTvMpc);
    const ScenarioMetrics& m = run.metrics;
    std::printf("%-17s success %d  rms p %.4f m  v %.4f m/s  o %.4f rad  margin %.2f N  final %.4f m %.4f rad\n",
                s.name.c_str(), m.success, m.rms_position_error_m, m.rms_velocity_error_m_s,
                m.rms_orientation_error_rad, m.min_pyramid_margin_n, m.final_position_error_m,
                m.final_orientation_error_rad);
    EXPECT_TRUE(m.success) << m.failure_reason;
    EXPECT_EQ(m.planner_failures, 0);
    EXPECT_FALSE(m.fell);
    EXPECT_LE(m.max_pyramid_violation_n, s.bounds.max_pyramid_violation_n);
    ASSERT_TRUE(bounds.count(s.name));
    EXPECT_LT(m.rms_position_error_m, bounds.at(s.name).rms_position_m);
    EXPECT_LT(m.rms_orientation_error_rad, bounds.at(s.name).rms_orientation_rad);
  }
}

}  // namespace
}  // namespace tvmpc::planner::compare
