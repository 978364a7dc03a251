// qp_bench [--repeat K] [--csv] FILE...: timing of the QP solver on JSON problems.
// For each problem: K cold solves; K warm solves started from the problem's own optimal active
// set; and an honest sequence of K consecutive problems, a random walk of the gradient
// (g_k,j = g_k−1,j·(1 + 1e-3·ξ_k,j), ξ uniform in [−1, 1], seed 7; H and A unchanged but
// refactorised every solve, as every solve does), each warm-started from the previous solve's
// active set, timed against cold solves of the same problems. Prints median/min/p90 wall time per solve. No
// assertions: figures only.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "common/qp/problem_io.hpp"
#include "common/qp/solver.hpp"

namespace {

using tvmpc::qp::Problem;
using tvmpc::qp::Result;
using tvmpc::qp::Solver;
using tvmpc::qp::Status;
using tvmpc::qp::WarmStart;

struct Stats {
  double median_us = 0, min_us = 0, p90_us = 0;
};

Stats Summarize(std::vector<double> times_us) {
  Stats s;
  if (times_us.empty()) return s;
  std::sort(times_us.begin(), times_us.end());
  s.min_us = times_us.front();
  s.median_us = times_us[times_us.size() / 2];
  s.p90_us = times_us[std::min(times_us.size() - 1, times_us.size() * 9 / 10)];
  return s;
}

template <typename F>
double TimeUs(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

std::string BaseName(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  const auto dot = name.rfind(".json");
  return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times the tvmpc QP solver on JSON problems (cold, warm, warm sequence)."};
  int repeat = 200;
  bool csv = false;
  std::vector<std::string> files;
  app.add_option("--repeat", repeat, "solves per measurement")->check(CLI::PositiveNumber);
  app.add_flag("--csv", csv, "print one CSV row per problem");
  app.add_option("files", files, "problem JSON files")->required();
  CLI11_PARSE(app, argc, argv);

  if (csv) {
    std::printf("problem,n,m,status,objective,max_violation,iterations,cold_median_us,"
                "warm_median_us\n");
  } else {
    std::printf("%-26s %4s %4s %-8s %22s %9s %5s | %27s | %27s | %8s %8s %5s\n", "problem", "n",
                "m", "status", "objective", "max_viol", "iter", "cold med/min/p90 us",
                "warm(own) med/min/p90 us", "seq cold", "seq warm", "w.it");
  }
  for (const std::string& file : files) {
    Problem problem;
    try {
      problem = tvmpc::qp::ReadProblemJson(file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 1;
    }
    const int n = problem.num_variables();
    const int m = problem.num_constraints();
    Solver solver(n, m);
    Result result;
    result.x.resize(n);
    result.y.resize(m);
    result.z.resize(n);

    std::vector<double> cold, warm;
    for (int k = 0; k < repeat; ++k) cold.push_back(TimeUs([&] { solver.Solve(problem, &result); }));
    const Result cold_result = result;
    const WarmStart own = solver.active_set();
    int warm_iterations = 0;
    for (int k = 0; k < repeat; ++k) {
      warm.push_back(TimeUs([&] { solver.Solve(problem, own, &result); }));
      warm_iterations = result.iterations;
    }

    // Honest sequence: perturbed gradients, each warm-started from the previous solve.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Problem> sequence(static_cast<size_t>(repeat), problem);
    for (size_t k = 1; k < sequence.size(); ++k) {
      sequence[k].g = sequence[k - 1].g;
      for (int j = 0; j < n; ++j) sequence[k].g(j) *= 1.0 + 1e-3 * unit(rng);
    }
    std::vector<double> seq_cold, seq_warm;
    double seq_iterations = 0;
    solver.Solve(sequence.front(), &result);
    WarmStart previous = solver.active_set();
    for (const Problem& p : sequence) {
      seq_cold.push_back(TimeUs([&] { solver.Solve(p, &result); }));
    }
    for (const Problem& p : sequence) {
      seq_warm.push_back(TimeUs([&] { solver.Solve(p, previous, &result); }));
      seq_iterations += result.iterations;
      previous = solver.active_set();
    }
    const Stats c = Summarize(cold), w = Summarize(warm);
    const Stats sc = Summarize(seq_cold), sw = Summarize(seq_warm);
    if (csv) {
      std::printf("%s,%d,%d,%s,%.16g,%.3g,%d,%.1f,%.1f\n", BaseName(file).c_str(), n, m,
                  tvmpc::qp::ToString(cold_result.status), cold_result.objective,
                  cold_result.primal_residual, cold_result.iterations, c.median_us, w.median_us);
    } else {
      std::printf("%-26s %4d %4d %-8s %22.16g %9.2g %5d | %8.1f %8.1f %9.1f | %8.1f %8.1f "
                  "%9.1f | %8.1f %8.1f %5.1f\n",
                  BaseName(file).c_str(), n, m, tvmpc::qp::ToString(cold_result.status),
                  cold_result.objective, cold_result.primal_residual, cold_result.iterations,
                  c.median_us, c.min_us, c.p90_us, w.median_us, w.min_us, w.p90_us, sc.median_us,
                  sw.median_us, seq_iterations / repeat);
      std::printf("%-26s dual_res %.2g compl %.2g warm(own) iterations %d\n", "",
                  cold_result.dual_residual, cold_result.complementarity, warm_iterations);
    }
  }
  return 0;
}
