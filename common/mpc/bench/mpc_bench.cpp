// mpc_bench [--csv] [--solvers] [--max-horizon N]:
//   default: time of one full planner update (linearize, discretize, condense, solve) in a
//   closed-loop trot at 0.5 m/s and 1 rad/s on the nonlinear SRBM, for N = 10, 20, 40 at dt =
//   0.026 s; the time-varying MPC (its default solver for that N) and, when it is built into
//   tvmpc_mpc, the convex-MPC baseline. Human output adds the condensing share (QP build alone).
//   --solvers: the TV-MPC's two QP solvers side by side on the same QPs of that trot, for N = 5,
//   10, 20, 40, 80, 100, 160 (up to --max-horizon): condensed + dense active set and stage-wise
//   Riccati interior point, each cold and warm (active set: the previous solve's active set;
//   interior point: the previous solution shifted by one step), the build time each needs (condense
//   vs discretize only), iterations, and the growth exponent of each column between N = 40 and 160.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <cmath>

#include "common/mpc/condensed_qp.hpp"
#include "common/mpc/heuristics.hpp"
#include "common/mpc/riccati_ipm.hpp"
#include "common/mpc/tests/test_support.hpp"
#include "common/mpc/tv_mpc.hpp"
#if __has_include("common/mpc/convex_mpc.hpp")
#include "common/mpc/convex_mpc.hpp"
#define TVMPC_HAVE_CONVEX_MPC 1
#endif

namespace tvmpc::mpc {
namespace {

constexpr double kDt = 0.026;
constexpr int kWarmUp = 20;
constexpr int kMeasured = 200;

struct Figures {
  double median_us = 0;
  double p90_us = 0;
  double qp_iterations = 0;  // mean per update
  double build_median_us = 0;
  int failures = 0;
};

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

// Runs the closed loop with `planner`; times Update() (and, for the TV-MPC, BuildCondensedQp
// alone).
Figures Run(Planner* planner, const TvMpcConfig& config, bool time_build) {
  testing::TrotDriver driver(config.body, config.horizon, kDt, Eigen::Vector3d(0.5, 0, 0), 1.0);
  PlannerInput input;
  PlannerOutput output;
  auto workspace = std::make_unique<CondensedQpWorkspace>();
  qp::Problem problem;
  std::vector<double> times;
  std::vector<double> build_times;
  Figures f;
  long iterations = 0;
  for (int step = 0; step < kWarmUp + kMeasured; ++step) {
    driver.Prepare(step, &input);
    if (time_build) {
      int n = 0;
      int m = 0;
      CondensedQpSize(input.schedule, &n, &m);
      if (problem.num_variables() != n || problem.num_constraints() != m) problem.Resize(n, m);
      const State x0 =
          MakeState(config.body, input.measured.position_world, input.measured.velocity_world,
                    input.measured.orientation, input.measured.omega_world);
      const auto t0 = std::chrono::steady_clock::now();
      BuildCondensedQp(config.body, config.weights.StateDiagonal(), config.weights.force,
                       input.schedule, x0, input.heuristic.data(), input.heuristic.data(),
                       workspace.get(), &problem);
      const auto t1 = std::chrono::steady_clock::now();
      if (step >= kWarmUp)
        build_times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    const auto t0 = std::chrono::steady_clock::now();
    const PlannerStatus status = planner->Update(input, &output);
    const auto t1 = std::chrono::steady_clock::now();
    if (status != PlannerStatus::kOk) ++f.failures;
    if (step >= kWarmUp) {
      times.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      iterations += output.qp_iterations;
    }
    driver.Advance(input, output);
  }
  f.median_us = Percentile(times, 0.5);
  f.p90_us = Percentile(times, 0.9);
  f.qp_iterations = static_cast<double>(iterations) / kMeasured;
  if (!build_times.empty()) f.build_median_us = Percentile(build_times, 0.5);
  return f;
}

double Us(std::chrono::steady_clock::time_point t0, std::chrono::steady_clock::time_point t1) {
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

struct SolverFigures {
  int horizon = 0;
  int updates = 0;
  double condense_us = 0, discretize_us = 0;        // medians
  double dense_cold_us = 0, dense_warm_us = 0;      // medians
  double ipm_cold_us = 0, ipm_warm_us = 0;          // medians
  double dense_cold_iter = 0, dense_warm_iter = 0;  // means
  double ipm_cold_iter = 0, ipm_warm_iter = 0;      // means
  double max_force_difference = 0;  // max over QPs of ‖u_ipm − u_dense‖∞ / max(1, ‖u_dense‖∞)
  int failures = 0;
};

// The trot closed loop driven by the TV-MPC with the Riccati interior point; at every measured
// step the same QP (linearized and tracked on the planner's own points of that step) is built and
// solved by each solver, cold and warm.
SolverFigures CompareSolvers(int N, int measured) {
  TvMpcConfig config;
  config.horizon = N;
  config.dt_s = kDt;
  config.qp_solver = QpSolverKind::kRiccatiIpm;
  TvMpc planner(config);
  testing::TrotDriver driver(config.body, N, kDt, Eigen::Vector3d(0.5, 0, 0), 1.0);
  const State weights = config.weights.StateDiagonal();
  auto ws = std::make_unique<CondensedQpWorkspace>();
  auto model = std::make_unique<HorizonModel>();
  for (auto& b : ws->model.bd) b.resize(kStateSize, kInputSize);
  for (auto& b : model->bd) b.resize(kStateSize, kInputSize);
  qp::Problem problem;
  qp::Solver dense(kInputSize * N, kRowsPerFoot * kNumLegs * N);
  RiccatiIpm ipm(N);
  qp::Result cold, warm, ipm_cold, ipm_warm;
  qp::WarmStart previous_active;
  Eigen::VectorXd shifted = Eigen::VectorXd::Zero(kInputSize * N);
  std::array<Input, kMaxHorizon> previous_forces{};
  bool have_previous = false;
  auto input = std::make_unique<PlannerInput>();
  auto output = std::make_unique<PlannerOutput>();
  auto local_schedule = std::make_unique<HorizonSchedule>();
  std::array<State, kMaxHorizon + 1> x_lin{};
  std::array<State, kMaxHorizon + 1> x_ref{};
  std::vector<double> t_condense, t_discretize, t_dc, t_dw, t_ic, t_iw;
  SolverFigures f;
  f.horizon = N;
  long it_dc = 0, it_dw = 0, it_ic = 0, it_iw = 0;
  const int warm_up = 10;
  for (int step = 0; step < warm_up + measured; ++step) {
    driver.Prepare(step, input.get());
    if (planner.Update(*input, output.get()) != PlannerStatus::kOk) ++f.failures;
    // The QP the planner solved at this step: its own linearization and reference, in the world
    // frame translated to the measured CoM (as TvMpc::Update poses it).
    const Eigen::Vector3d origin = input->measured.position_world;
    const double mass = config.body.mass_kg;
    const State x0 = ShiftOrigin(
        MakeState(config.body, input->measured.position_world, input->measured.velocity_world,
                  input->measured.orientation, input->measured.omega_world),
        origin, mass);
    for (int k = 0; k <= N; ++k) {
      x_lin[static_cast<size_t>(k)] = ShiftOrigin(planner.linearization()[k], origin, mass);
      x_ref[static_cast<size_t>(k)] = ShiftOrigin(planner.reference()[k], origin, mass);
    }
    *local_schedule = input->schedule;
    for (int k = 0; k < N; ++k) {
      for (auto& p : local_schedule->foot_position_world[k]) p -= origin;
    }
    const HorizonSchedule& schedule = *local_schedule;
    int n = 0;
    int m = 0;
    CondensedQpSize(schedule, &n, &m);
    if (problem.num_variables() != n || problem.num_constraints() != m) problem.Resize(n, m);
    auto t0 = std::chrono::steady_clock::now();
    const bool built = BuildCondensedQp(config.body, weights, config.weights.force, schedule, x0,
                                        x_lin.data(), x_ref.data(), ws.get(), &problem);
    auto t1 = std::chrono::steady_clock::now();
    DiscretizeHorizon(config.body, schedule, x_lin.data(), model.get());
    auto t2 = std::chrono::steady_clock::now();
    if (!built) ++f.failures;
    const bool record = step >= warm_up;
    if (record) {
      t_condense.push_back(Us(t0, t1));
      t_discretize.push_back(Us(t1, t2));
    }
    t0 = std::chrono::steady_clock::now();
    dense.Solve(problem, &cold);
    t1 = std::chrono::steady_clock::now();
    const qp::WarmStart this_active = dense.active_set();
    if (have_previous) dense.Solve(problem, previous_active, &warm);
    t2 = std::chrono::steady_clock::now();
    previous_active = this_active;

    StageQp sqp;
    sqp.schedule = &schedule;
    sqp.model = model.get();
    sqp.x0 = x0;
    sqp.x_ref = x_ref.data();
    sqp.weights = weights;
    sqp.force_weight = config.weights.force;
    // Warm guess: the previous solution one step on, for feet in contact then and now.
    ShiftedForceGuess(schedule, previous_forces.data(), shifted);
    auto t3 = std::chrono::steady_clock::now();
    ipm.Solve(sqp, nullptr, &ipm_cold);
    auto t4 = std::chrono::steady_clock::now();
    if (have_previous) ipm.Solve(sqp, &shifted, &ipm_warm);
    auto t5 = std::chrono::steady_clock::now();
    if (cold.status != qp::Status::kOptimal || ipm_cold.status != qp::Status::kOptimal ||
        (have_previous &&
         (warm.status != qp::Status::kOptimal || ipm_warm.status != qp::Status::kOptimal))) {
      ++f.failures;
    }
    if (record && have_previous) {
      t_dc.push_back(Us(t0, t1));
      t_dw.push_back(Us(t1, t2));
      t_ic.push_back(Us(t3, t4));
      t_iw.push_back(Us(t4, t5));
      it_dc += cold.iterations;
      it_dw += warm.iterations;
      it_ic += ipm_cold.iterations;
      it_iw += ipm_warm.iterations;
      const double diff =
          (ipm_cold.x - cold.x).cwiseAbs().maxCoeff() / std::max(1.0, cold.x.cwiseAbs().maxCoeff());
      f.max_force_difference = std::max(f.max_force_difference, diff);
    }
    // The previous solution in full 12-force layout.
    RolloutHorizon(schedule, *model, x0, ipm_cold.x, previous_forces.data(),
                   std::array<State, kMaxHorizon + 1>().data());
    have_previous = true;
    driver.Advance(*input, *output);
  }
  const auto mean = [&](long total) { return static_cast<double>(total) / t_dc.size(); };
  f.updates = static_cast<int>(t_dc.size());
  f.condense_us = Percentile(t_condense, 0.5);
  f.discretize_us = Percentile(t_discretize, 0.5);
  f.dense_cold_us = Percentile(t_dc, 0.5);
  f.dense_warm_us = Percentile(t_dw, 0.5);
  f.ipm_cold_us = Percentile(t_ic, 0.5);
  f.ipm_warm_us = Percentile(t_iw, 0.5);
  f.dense_cold_iter = mean(it_dc);
  f.dense_warm_iter = mean(it_dw);
  f.ipm_cold_iter = mean(it_ic);
  f.ipm_warm_iter = mean(it_iw);
  return f;
}

int RunSolverComparison(bool csv, int max_horizon) {
  std::vector<SolverFigures> rows;
  if (csv) {
    std::printf(
        "horizon,updates,condense_us,dense_cold_us,dense_warm_us,dense_cold_iter,dense_warm_iter,"
        "discretize_us,ipm_cold_us,ipm_warm_us,ipm_cold_iter,ipm_warm_iter,max_force_difference,"
        "failures\n");
  } else {
    std::printf("%4s %5s | %9s %10s %10s %7s %7s | %9s %9s %9s %6s %6s | %8s %4s\n", "N", "QPs",
                "condense", "dense_cold", "dense_warm", "it_cold", "it_warm", "discretz",
                "ipm_cold", "ipm_warm", "it_c", "it_w", "max_du", "fail");
  }
  for (int N : {5, 10, 20, 40, 80, 100, 160}) {
    if (N > max_horizon) break;
    const int measured = N <= 40 ? 200 : (N <= 100 ? 60 : 30);
    const SolverFigures f = CompareSolvers(N, measured);
    rows.push_back(f);
    if (csv) {
      std::printf("%d,%d,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.2e,%d\n", N, f.updates,
                  f.condense_us, f.dense_cold_us, f.dense_warm_us, f.dense_cold_iter,
                  f.dense_warm_iter, f.discretize_us, f.ipm_cold_us, f.ipm_warm_us, f.ipm_cold_iter,
                  f.ipm_warm_iter, f.max_force_difference, f.failures);
    } else {
      std::printf(
          "%4d %5d | %9.1f %10.1f %10.1f %7.1f %7.1f | %9.1f %9.1f %9.1f %6.1f %6.1f | %8.1e %4d\n",
          N, f.updates, f.condense_us, f.dense_cold_us, f.dense_warm_us, f.dense_cold_iter,
          f.dense_warm_iter, f.discretize_us, f.ipm_cold_us, f.ipm_warm_us, f.ipm_cold_iter,
          f.ipm_warm_iter, f.max_force_difference, f.failures);
    }
    std::fflush(stdout);
  }
  // Growth exponent between N = 40 and the largest N measured: t ∝ N^p.
  const SolverFigures* a = nullptr;
  for (const auto& r : rows) {
    if (r.horizon == 40) a = &r;
  }
  const SolverFigures& b = rows.back();
  if (a != nullptr && b.horizon > 40 && !csv) {
    const double span = std::log(static_cast<double>(b.horizon) / a->horizon);
    auto p = [&](double ta, double tb) { return std::log(tb / ta) / span; };
    std::printf(
        "growth exponent N = 40 -> %d (build + solve): dense cold %.2f, dense warm %.2f, "
        "riccati_ipm cold %.2f, riccati_ipm warm %.2f\n",
        b.horizon, p(a->condense_us + a->dense_cold_us, b.condense_us + b.dense_cold_us),
        p(a->condense_us + a->dense_warm_us, b.condense_us + b.dense_warm_us),
        p(a->discretize_us + a->ipm_cold_us, b.discretize_us + b.ipm_cold_us),
        p(a->discretize_us + a->ipm_warm_us, b.discretize_us + b.ipm_warm_us));
  }
  int failures = 0;
  for (const auto& r : rows) failures += r.failures;
  return failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace tvmpc::mpc

int main(int argc, char** argv) {
  using namespace tvmpc::mpc;
  bool csv = false;
  bool solvers = false;
  int max_horizon = 160;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0) {
      csv = true;
    } else if (std::strcmp(argv[i], "--solvers") == 0) {
      solvers = true;
    } else if (std::strcmp(argv[i], "--max-horizon") == 0 && i + 1 < argc) {
      max_horizon = std::atoi(argv[++i]);
      if (max_horizon < 10 || max_horizon > kMaxHorizon) {
        std::fprintf(stderr, "--max-horizon: expected 10..%d\n", kMaxHorizon);
        return 2;
      }
    } else {
      std::fprintf(stderr, "usage: %s [--csv] [--solvers] [--max-horizon N]\n", argv[0]);
      return 2;
    }
  }
  if (solvers) return RunSolverComparison(csv, max_horizon);
  if (csv) {
    std::printf("planner,horizon,dt,median_us,p90_us,qp_iterations\n");
  } else {
    std::printf("%-11s %7s %6s %10s %10s %8s %14s %8s\n", "planner", "horizon", "dt", "median_us",
                "p90_us", "qp_iter", "condense_us", "failures");
  }
  auto print = [csv](const char* name, int N, const Figures& f, bool with_build) {
    if (csv) {
      std::printf("%s,%d,%.3f,%.1f,%.1f,%.1f\n", name, N, kDt, f.median_us, f.p90_us,
                  f.qp_iterations);
    } else if (with_build) {
      std::printf("%-11s %7d %6.3f %10.1f %10.1f %8.1f %14.1f %8d\n", name, N, kDt, f.median_us,
                  f.p90_us, f.qp_iterations, f.build_median_us, f.failures);
    } else {
      std::printf("%-11s %7d %6.3f %10.1f %10.1f %8.1f %14s %8d\n", name, N, kDt, f.median_us,
                  f.p90_us, f.qp_iterations, "-", f.failures);
    }
  };
  for (int N : {10, 20, 40}) {
    TvMpcConfig config;
    config.horizon = N;
    config.dt_s = kDt;
    TvMpc tv(config);
    print("tv_mpc", N, Run(&tv, config, !csv), !csv);
#ifdef TVMPC_HAVE_CONVEX_MPC
    ConvexMpcConfig cc;
    cc.horizon = N;
    cc.dt_s = kDt;
    cc.body = config.body;
    ConvexMpc convex(cc);
    print("convex_mpc", N, Run(&convex, config, false), false);
#endif
  }
  return 0;
}
