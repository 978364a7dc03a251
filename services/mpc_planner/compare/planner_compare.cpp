// planner_compare: the paper's motions on the nonlinear SRBM, offline, once with the time-varying MPC and once
// with the convex-MPC baseline (docs/results.md explains every column). Prints a table (or CSV with --csv);
// --trajectory-dir writes the leap's executed and predicted trajectories for tools that draw the Fig. 5 analogue
// (services/mpc_planner/compare/plot_leap.py).
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "services/mpc_planner/compare/closed_loop.hpp"
#include "services/mpc_planner/compare/scenario.hpp"
#include "services/mpc_planner/planner_config.hpp"

namespace {

using tvmpc::planner::PlannerChoice;
using tvmpc::planner::compare::ScenarioRun;

void WriteStateRow(std::ofstream& out, double t, const tvmpc::mpc::State& x) {
  out << t;
  for (int i = 0; i < 3; ++i) out << ',' << x(i);
  for (int i = 0; i < 4; ++i) out << ',' << x(tvmpc::mpc::kQuat + i);
  out << '\n';
}

void WriteLeapTrajectories(const ScenarioRun& run, const std::string& dir) {
  const std::string prefix = dir + "/" + run.scenario + "_" + run.planner;
  const std::string header = "t_s,x_m,y_m,z_m,qw,qx,qy,qz\n";
  {
    std::ofstream out(prefix + "_executed.csv");
    if (!out) throw std::runtime_error("cannot write " + prefix + "_executed.csv");
    out << header;
    for (const auto& s : run.steps) WriteStateRow(out, s.time_s, s.state);
  }
  const int plan_steps[2] = {run.trigger_step, run.lift_off_step - 1};
  const char* labels[2] = {"trigger", "liftoff"};
  for (int i = 0; i < 2; ++i) {
    if (plan_steps[i] < 0 || plan_steps[i] >= static_cast<int>(run.steps.size())) continue;
    const auto& s = run.steps[static_cast<size_t>(plan_steps[i])];
    const std::string path = prefix + "_predicted_" + labels[i] + ".csv";
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    out << header;
    for (int n = 0; n <= run.horizon; ++n) WriteStateRow(out, s.time_s + n * run.dt_s, s.predicted[static_cast<size_t>(n)]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Offline SRBM comparison of the time-varying MPC and the convex-MPC baseline on the paper's motions"};
  std::string config_path = std::string(TVMPC_SOURCE_DIR) + "/configs/mpc_planner.yaml";
  std::string only;
  std::string trajectory_dir;
  bool csv = false;
  int substeps = 8;
  double plant_scale = 1.0;
  app.add_option("--config", config_path, "planner config (weights, dt, body, footstep parameters)");
  app.add_option("--scenario", only, "run only this scenario");
  app.add_option("--trajectory-dir", trajectory_dir, "write leap trajectories (CSV) into this folder");
  app.add_option("--substeps", substeps, "RK4 steps per MPC step")->check(CLI::Range(1, 1000));
  app.add_option("--plant-scale", plant_scale, "multiply the simulated body's mass and inertia (model mismatch)")
      ->check(CLI::Range(0.5, 2.0));
  app.add_flag("--csv", csv, "print CSV instead of the table");
  CLI11_PARSE(app, argc, argv);

  try {
    const tvmpc::planner::PlannerConfig base = tvmpc::planner::LoadPlannerConfigFile(config_path);
    if (csv) {
      std::printf(
          "scenario,planner,success,planner_failures,rms_position_m,rms_velocity_m_s,rms_orientation_rad,"
          "min_pyramid_margin_n,max_pyramid_violation_n,final_position_m,final_orientation_rad,"
          "mean_velocity_error_m_s,mean_yaw_rate_error_rad_s,solve_median_us,solve_p90_us,reason\n");
    } else {
      std::printf("OFFLINE SRBM results (nonlinear SRBM, RK4 x%d per %.3f s MPC step, plant mass/inertia x%.2f, "
                  "config %s)\n", substeps, base.dt_s(), plant_scale, config_path.c_str());
      std::printf("%-17s %-10s %-4s %4s %8s %8s %8s %9s %8s %8s %8s %8s %8s  %s\n", "scenario", "planner", "ok",
                  "fail", "rms_p_m", "rms_v", "rms_o", "margin_N", "fin_p_m", "fin_o", "v_err", "med_us", "p90_us",
                  "reason");
    }
    int matched = 0;
    for (const auto& scenario : tvmpc::planner::compare::PaperScenarios()) {
      if (!only.empty() && scenario.name != only) continue;
      ++matched;
      for (PlannerChoice choice : {PlannerChoice::kTvMpc, PlannerChoice::kConvexMpc}) {
        const ScenarioRun run = tvmpc::planner::compare::RunScenario(scenario, base, choice, substeps, plant_scale);
        const auto& m = run.metrics;
        if (csv) {
          std::printf("%s,%s,%d,%d,%.5f,%.5f,%.5f,%.3f,%.3g,%.5f,%.5f,%.4f,%.4f,%.1f,%.1f,\"%s\"\n",
                      run.scenario.c_str(), run.planner.c_str(), m.success ? 1 : 0, m.planner_failures,
                      m.rms_position_error_m, m.rms_velocity_error_m_s, m.rms_orientation_error_rad,
                      m.min_pyramid_margin_n, m.max_pyramid_violation_n, m.final_position_error_m,
                      m.final_orientation_error_rad, m.mean_velocity_error_m_s, m.mean_yaw_rate_error_rad_s,
                      m.solve_median_us, m.solve_p90_us, m.failure_reason.c_str());
        } else {
          std::printf("%-17s %-10s %-4s %4d %8.4f %8.4f %8.4f %9.2f %8.4f %8.4f %8.4f %8.0f %8.0f  %s\n",
                      run.scenario.c_str(), run.planner.c_str(), m.success ? "yes" : "NO", m.planner_failures,
                      m.rms_position_error_m, m.rms_velocity_error_m_s, m.rms_orientation_error_rad,
                      m.min_pyramid_margin_n, m.final_position_error_m, m.final_orientation_error_rad,
                      m.mean_velocity_error_m_s, m.solve_median_us, m.solve_p90_us, m.failure_reason.c_str());
        }
        if (!trajectory_dir.empty() && run.trigger_step >= 0) WriteLeapTrajectories(run, trajectory_dir);
      }
    }
    if (matched == 0) {
      std::fprintf(stderr, "planner_compare: no scenario named '%s'\n", only.c_str());
      return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "planner_compare: %s\n", e.what());
    return 1;
  }
  return 0;
}
