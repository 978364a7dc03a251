// mpc_bench [--csv]: time of one full planner update (linearize, discretize, condense, solve) in a
// closed-loop trot at 0.5 m/s and 1 rad/s on the nonlinear SRBM, for N = 10, 20, 40 at dt = 0.026
// s; the time-varying MPC and, when it is built into tvmpc_mpc, the convex-MPC baseline. Human
// output adds the condensing share (QP build alone).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "common/mpc/condensed_qp.hpp"
#include "common/mpc/heuristics.hpp"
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

}  // namespace
}  // namespace tvmpc::mpc

int main(int argc, char** argv) {
  using namespace tvmpc::mpc;
  bool csv = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0) {
      csv = true;
    } else {
      std::fprintf(stderr, "usage: %s [--csv]\n", argv[0]);
      return 2;
    }
  }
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
