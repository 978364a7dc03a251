// Correctness of qp::Solver: KKT of random, degenerate and fixed-variable problems, objective
// against brute-force enumeration, infeasible/unbounded/invalid inputs, warm starts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "common/qp/kkt.hpp"
#include "common/qp/solver.hpp"
#include "common/qp/tests/random_problems.hpp"

namespace tvmpc::qp {
namespace {

using testing::BruteForceOptimum;
using testing::RandomProblem;
using testing::RandomProblemOptions;

constexpr double kKktTolerance = 1e-8;

Result SolveChecked(const Problem& p, Status expected = Status::kOptimal) {
  Solver solver(p.num_variables(), p.num_constraints());
  Result result;
  EXPECT_EQ(solver.Solve(p, &result), expected) << ToString(result.status);
  return result;
}

void ExpectKkt(const Problem& p, const Result& result, const std::string& what) {
  ASSERT_EQ(result.status, Status::kOptimal) << what;
  const KktResiduals res = ComputeKktResiduals(p, result.x, result.y, result.z);
  EXPECT_LE(res.primal, kKktTolerance) << what;
  EXPECT_LE(res.dual, kKktTolerance) << what;
  EXPECT_LE(res.complementarity, kKktTolerance) << what;
  // The solver's own report must agree with the independent check.
  EXPECT_NEAR(result.objective, res.objective, 1e-12 * (1.0 + std::abs(res.objective))) << what;
  EXPECT_NEAR(result.primal_residual, res.primal, 1e-12) << what;
  EXPECT_NEAR(result.dual_residual, res.dual, 1e-12) << what;
}

TEST(QpSolver, RandomFeasibleProblemsSatisfyKkt) {
  std::mt19937 rng(12345);
  const int sizes[][2] = {{5, 3}, {5, 12}, {10, 25}, {30, 60}, {60, 100}, {120, 150}, {300, 200}};
  for (const auto& size : sizes) {
    for (int eq : {0, 1}) {
      for (int trial = 0; trial < (size[0] >= 120 ? 1 : 4); ++trial) {
        RandomProblemOptions o;
        o.n = size[0];
        o.m = size[1];
        o.num_equalities = eq ? std::max(1, size[0] / 5) : 0;
        const Problem p = RandomProblem(o, &rng);
        ExpectKkt(p, SolveChecked(p),
                  "n=" + std::to_string(o.n) + " m=" + std::to_string(o.m) +
                      " eq=" + std::to_string(o.num_equalities) + " trial " +
                      std::to_string(trial));
      }
    }
  }
}

TEST(QpSolver, FixedVariablesAreEliminated) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 6; ++trial) {
    RandomProblemOptions o;
    o.n = 20;
    o.m = 30;
    o.num_fixed = 3 + trial;
    o.num_equalities = trial % 2 ? 2 : 0;
    const Problem p = RandomProblem(o, &rng);
    const Result result = SolveChecked(p);
    ExpectKkt(p, result, "fixed trial " + std::to_string(trial));
    for (int j = 0; j < o.n; ++j) {
      if (p.lb(j) == p.ub(j)) {
        EXPECT_EQ(result.x(j), p.lb(j));
      }
    }
  }
}

TEST(QpSolver, AllVariablesFixedAndNoRows) {
  Problem p;
  p.Resize(3, 1);
  p.H.setIdentity();
  p.g << 1, 2, 3;
  p.lb << 1, 2, 3;
  p.ub = p.lb;
  p.A << 1, 1, 1;
  p.lbA << 0;
  const Result result = SolveChecked(p);
  ExpectKkt(p, result, "all fixed");
  EXPECT_EQ(result.x, p.lb);
  p.lbA << 7;  // 1 + 2 + 3 = 6 < 7: a row with no free variable that cannot hold
  SolveChecked(p, Status::kInfeasible);

  Problem unconstrained;
  unconstrained.H = 2.0 * Eigen::MatrixXd::Identity(2, 2);
  unconstrained.g = Eigen::Vector2d(2.0, -4.0);
  unconstrained.lb = Eigen::Vector2d::Constant(-kInfinity);
  unconstrained.ub = Eigen::Vector2d::Constant(kInfinity);
  unconstrained.lbA.resize(0);
  unconstrained.ubA.resize(0);  // A left 0×0: no rows
  const Result free_result = SolveChecked(unconstrained);
  ExpectKkt(unconstrained, free_result, "no rows");
  EXPECT_NEAR(free_result.x(0), -1.0, 1e-14);
  EXPECT_NEAR(free_result.x(1), 2.0, 1e-14);
}

TEST(QpSolver, DegenerateProblemsSatisfyKkt) {
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 8; ++trial) {
    RandomProblemOptions o;
    o.n = 15;
    o.m = 40;
    o.tight_fraction = 0.9;  // many sides exactly at x_feas: degenerate vertex
    o.duplicated_rows = 6;
    o.num_equalities = trial % 2 ? 3 : 0;
    Problem p = RandomProblem(o, &rng);
    // A redundant equality: the sum of the first two equality rows.
    if (o.num_equalities > 0) {
      p.A.row(o.num_equalities) = p.A.row(0) + p.A.row(1);
      p.lbA(o.num_equalities) = p.ubA(o.num_equalities) = p.lbA(0) + p.lbA(1);
    }
    ExpectKkt(p, SolveChecked(p), "degenerate trial " + std::to_string(trial));
  }
}

TEST(QpSolver, ManySeededMixedProblemsSatisfyKkt) {
  // A sweep over structure: sizes, equalities, fixed variables, duplicated rows, tight sides.
  std::mt19937 rng(8080);
  int solved = 0;
  for (int trial = 0; trial < 400; ++trial) {
    RandomProblemOptions o;
    o.n = 3 + static_cast<int>(rng() % 40);
    o.m = static_cast<int>(rng() % (2 * o.n + 1));
    o.num_equalities = static_cast<int>(rng() % (o.n / 3 + 1));
    o.num_equalities = std::min(o.num_equalities, o.m);
    o.num_fixed = static_cast<int>(rng() % 3);
    o.duplicated_rows = o.m > 4 ? static_cast<int>(rng() % 3) : 0;
    o.tight_fraction = (rng() % 4) * 0.3;
    o.bound_fraction = (rng() % 3) * 0.5;
    const Problem p = RandomProblem(o, &rng);
    Solver solver(o.n, o.m);
    Result result;
    const Status status = solver.Solve(p, &result);
    // Fixed variables and equalities at x_feas keep every problem feasible.
    ASSERT_EQ(status, Status::kOptimal) << "trial " << trial << " " << ToString(status);
    ExpectKkt(p, result, "mixed trial " + std::to_string(trial));
    ++solved;
  }
  EXPECT_EQ(solved, 400);
}

TEST(QpSolver, IllConditionedHessianSatisfiesKkt) {
  // H = U diag(1 … 1e-7) Uᵀ: still positive definite (no proximal mode), condition 1e7.
  std::mt19937 rng(606);
  for (int trial = 0; trial < 10; ++trial) {
    RandomProblemOptions o;
    o.n = 30;
    o.m = 40;
    o.num_equalities = trial % 2 ? 4 : 0;
    Problem p = RandomProblem(o, &rng);
    const Eigen::MatrixXd G = testing::RandomGaussianMatrix(o.n, o.n, &rng);
    const Eigen::MatrixXd U = Eigen::HouseholderQR<Eigen::MatrixXd>(G).householderQ();
    const Eigen::VectorXd eig =
        Eigen::VectorXd::LinSpaced(o.n, 0.0, -7.0).unaryExpr([](double e) { return std::pow(10.0, e); });
    p.H = U * eig.asDiagonal() * U.transpose();
    p.H = 0.5 * (p.H + p.H.transpose()).eval();
    Solver solver(o.n, o.m);
    Result result;
    ASSERT_EQ(solver.Solve(p, &result), Status::kOptimal) << "trial " << trial;
    const KktResiduals res = ComputeKktResiduals(p, result.x, result.y, result.z);
    EXPECT_LE(res.primal, 1e-8) << "trial " << trial;
    EXPECT_LE(res.dual, 1e-8) << "trial " << trial;
    EXPECT_LE(res.complementarity, 1e-8) << "trial " << trial;
  }
}

TEST(QpSolver, WeaklyActiveConstraintHasZeroMultiplier) {
  // Unconstrained minimum x0 lies exactly on the boundary of a·x ≥ a·x0.
  std::mt19937 rng(5);
  RandomProblemOptions o;
  o.n = 8;
  o.m = 0;
  o.bound_fraction = 0.0;
  Problem p = RandomProblem(o, &rng);
  Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(8, -1.0, 1.0);
  p.g = -p.H * x0;
  p.A = Eigen::MatrixXd::Ones(3, 8);
  p.A.row(1) = Eigen::VectorXd::LinSpaced(8, 0.0, 1.0).transpose();
  p.A.row(2) = p.A.row(1);  // duplicate, also weakly active
  p.lbA = p.A * x0;
  p.ubA = Eigen::VectorXd::Constant(3, kInfinity);
  const Result result = SolveChecked(p);
  ExpectKkt(p, result, "weakly active");
  EXPECT_LE((result.x - x0).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_LE(result.y.lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(QpSolver, ObjectiveMatchesBruteForceEnumeration) {
  std::mt19937 rng(99);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    RandomProblemOptions o;
    o.n = 2 + trial % 3;
    o.m = 1 + trial % 4;
    o.num_equalities = trial % 5 == 0 ? 1 : 0;
    o.bound_fraction = 0.5;
    const Problem p = RandomProblem(o, &rng);
    if (o.n + o.m > 8) continue;
    const double reference = BruteForceOptimum(p, 1e-9);
    ASSERT_TRUE(std::isfinite(reference)) << "feasible by construction, trial " << trial;
    const Result result = SolveChecked(p);
    EXPECT_NEAR(result.objective, reference, 1e-9 * (1.0 + std::abs(reference)))
        << "trial " << trial;
    ++compared;
  }
  EXPECT_GE(compared, 40);
}

TEST(QpSolver, InfeasibleProblemsAreDetected) {
  // Two rows: x0 + x1 ≥ 2 and x0 + x1 ≤ 1.
  Problem p;
  p.Resize(2, 2);
  p.H.setIdentity();
  p.A << 1, 1, 1, 1;
  p.lbA << 2, -kInfinity;
  p.ubA << kInfinity, 1;
  SolveChecked(p, Status::kInfeasible);

  // Row against bounds: x0 + x1 ≥ 3 with 0 ≤ x ≤ 1.
  Problem q;
  q.Resize(2, 1);
  q.H.setIdentity();
  q.A << 1, 1;
  q.lbA << 3;
  q.lb.setZero();
  q.ub.setOnes();
  SolveChecked(q, Status::kInfeasible);

  // Inconsistent dependent equalities.
  Problem e;
  e.Resize(3, 2);
  e.H.setIdentity();
  e.A << 1, 2, 3, 2, 4, 6;
  e.lbA << 1, 3;
  e.ubA = e.lbA;
  SolveChecked(e, Status::kInfeasible);

  // Random: a feasible problem plus the negation of one of its rows shifted beyond it.
  std::mt19937 rng(31);
  for (int trial = 0; trial < 10; ++trial) {
    RandomProblemOptions o;
    o.n = 12;
    o.m = 20;
    Problem r = RandomProblem(o, &rng);
    // Rows 3 and 4 lower-bounded; row 19 = row 3 + row 4 bounded above below their sum.
    for (int k : {3, 4}) {
      if (!(std::abs(r.lbA(k)) < kInfinity)) r.lbA(k) = -1e3;
      r.ubA(k) = kInfinity;
    }
    r.A.row(19) = r.A.row(3) + r.A.row(4);
    r.lbA(19) = -kInfinity;
    r.ubA(19) = r.lbA(3) + r.lbA(4) - 1.0;
    SolveChecked(r, Status::kInfeasible);
  }
}

TEST(QpSolver, SemidefiniteUnboundedIsDetected) {
  // min ½x0² − x1 with x1 only bounded below: unbounded along +x1.
  Problem p;
  p.Resize(2, 1);
  p.H(0, 0) = 1.0;
  p.g << 0.0, -1.0;
  p.A << 1.0, 0.0;
  p.lbA << -1.0;
  p.ubA << 1.0;
  p.lb(1) = 0.0;
  Solver solver(2, 1);
  Result result;
  EXPECT_EQ(solver.Solve(p, &result), Status::kUnbounded);
  EXPECT_LT(result.iterations, 1000);

  // Linear program (H = 0) unbounded through a row direction.
  Problem lp;
  lp.Resize(3, 2);
  lp.g << 1.0, 1.0, -1.0;
  lp.A << 1, 0, 0, 0, 1, 0;
  lp.lbA << 0, 0;
  lp.ubA << 5, 5;
  Solver lp_solver(3, 2);
  EXPECT_EQ(lp_solver.Solve(lp, &result), Status::kUnbounded);
  EXPECT_LT(result.iterations, 1000);
}

TEST(QpSolver, SemidefiniteBoundedProblemsAreSolved) {
  // Same objective with x1 ≤ 5: optimum x = (0, 5), objective −5.
  Problem p;
  p.Resize(2, 1);
  p.H(0, 0) = 1.0;
  p.g << 0.0, -1.0;
  p.A << 1.0, 0.0;
  p.lbA << -1.0;
  p.ubA << 1.0;
  p.ub(1) = 5.0;
  Result result = SolveChecked(p);
  ExpectKkt(p, result, "semidefinite 2d");
  EXPECT_NEAR(result.objective, -5.0, 1e-9);

  // min ½x0² s.t. x0 + x1 = 1 (x1 has no curvature but is fixed by the equality): x = (0, 1).
  Problem e;
  e.Resize(2, 1);
  e.H(0, 0) = 1.0;
  e.A << 1.0, 1.0;
  e.lbA << 1.0;
  e.ubA << 1.0;
  result = SolveChecked(e);
  ExpectKkt(e, result, "semidefinite with equality");
  EXPECT_NEAR(result.x(0), 0.0, 1e-9);
  EXPECT_NEAR(result.x(1), 1.0, 1e-9);

  // Random low-rank H with box bounds on every variable.
  std::mt19937 rng(8);
  for (int trial = 0; trial < 4; ++trial) {
    RandomProblemOptions o;
    o.n = 10;
    o.m = 6;
    o.bound_fraction = 1.0;
    Problem q = RandomProblem(o, &rng);
    const Eigen::MatrixXd B = testing::RandomGaussianMatrix(10, 4, &rng);
    q.H = B * B.transpose();
    ExpectKkt(q, SolveChecked(q), "low-rank trial " + std::to_string(trial));
  }
}

TEST(QpSolver, InvalidInputIsRejected) {
  std::mt19937 rng(3);
  RandomProblemOptions o;
  o.n = 6;
  o.m = 4;
  const Problem good = RandomProblem(o, &rng);
  Solver solver(6, 4);
  Result result;
  ASSERT_EQ(solver.Solve(good, &result), Status::kOptimal);
  auto expect_invalid = [&](Problem p, const char* what) {
    EXPECT_EQ(solver.Solve(p, &result), Status::kInvalidInput) << what;
    EXPECT_EQ(result.status, Status::kInvalidInput) << what;
  };
  Problem p = good;
  p.H(1, 2) = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(p, "NaN in H");
  p = good;
  p.g(0) = std::numeric_limits<double>::infinity();
  expect_invalid(p, "inf in g");
  p = good;
  p.A(0, 0) = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(p, "NaN in A");
  p = good;
  p.lbA(1) = std::numeric_limits<double>::quiet_NaN();
  expect_invalid(p, "NaN bound");
  p = good;
  p.lb(2) = 1.0;
  p.ub(2) = 0.0;
  expect_invalid(p, "lb > ub");
  p = good;
  p.lbA(2) = 1.0;
  p.ubA(2) = 0.0;
  expect_invalid(p, "lbA > ubA");
  p = good;
  p.g.resize(5);
  expect_invalid(p, "size mismatch g");
  p = good;
  p.lbA.resize(3);
  expect_invalid(p, "size mismatch lbA");
  p = good;
  p.H(0, 1) += 1.0;
  expect_invalid(p, "asymmetric H");
  Problem big;
  big.Resize(7, 4);
  big.H.setIdentity();
  expect_invalid(big, "larger than workspace");
  WarmStart bad_warm;
  bad_warm.bounds_active = Eigen::VectorXi::Constant(6, 5);
  bad_warm.rows_active = Eigen::VectorXi::Zero(4);
  EXPECT_EQ(solver.Solve(good, bad_warm, &result), Status::kInvalidInput);
  // The solver still works afterwards.
  EXPECT_EQ(solver.Solve(good, &result), Status::kOptimal);
}

TEST(QpSolver, ConstructorRejectsBadSettings) {
  EXPECT_THROW(Solver(-1, 3), std::invalid_argument);
  Settings settings;
  settings.max_iterations = 0;
  EXPECT_THROW(Solver(3, 3, settings), std::invalid_argument);
  settings = Settings{};
  settings.primal_tolerance = -1.0;
  EXPECT_THROW(Solver(3, 3, settings), std::invalid_argument);
  settings = Settings{};
  settings.dual_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(Solver(3, 3, settings), std::invalid_argument);
  EXPECT_NO_THROW(Solver(0, 0));
}

TEST(QpSolver, WarmStartGivesTheColdAnswer) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 10; ++trial) {
    RandomProblemOptions o;
    o.n = 25;
    o.m = 50;
    o.num_equalities = trial % 3 == 0 ? 3 : 0;
    o.num_fixed = trial % 4 == 1 ? 2 : 0;
    const Problem p = RandomProblem(o, &rng);
    Solver solver(o.n, o.m);
    Result cold, warm;
    ASSERT_EQ(solver.Solve(p, &cold), Status::kOptimal);
    const WarmStart own = solver.active_set();
    ASSERT_EQ(solver.Solve(p, own, &warm), Status::kOptimal);
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-9);
    EXPECT_EQ(warm.iterations, 0) << "own optimal active set needs no further iteration";
    ExpectKkt(p, warm, "warm own");

    // Warm start from an unrelated active set: every row and bound marked as a random side.
    WarmStart junk;
    junk.bounds_active.resize(o.n);
    junk.rows_active.resize(o.m);
    for (int j = 0; j < o.n; ++j) junk.bounds_active(j) = static_cast<int>(rng() % 3) - 1;
    for (int i = 0; i < o.m; ++i) junk.rows_active(i) = static_cast<int>(rng() % 3) - 1;
    ASSERT_EQ(solver.Solve(p, junk, &warm), Status::kOptimal);
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-8);
    ExpectKkt(p, warm, "warm junk");

    // Warm start of a perturbed problem from the previous active set.
    Problem next = p;
    for (int j = 0; j < o.n; ++j) next.g(j) *= 1.0 + 0.02 * std::sin(j + trial);
    Result next_cold;
    Solver fresh(o.n, o.m);
    ASSERT_EQ(fresh.Solve(next, &next_cold), Status::kOptimal);
    ASSERT_EQ(solver.Solve(next, own, &warm), Status::kOptimal);
    EXPECT_LE((warm.x - next_cold.x).lpNorm<Eigen::Infinity>(), 1e-8);
  }
}

TEST(QpSolver, EmptyOrMismatchedWarmStartIsCold) {
  std::mt19937 rng(6);
  RandomProblemOptions o;
  const Problem p = RandomProblem(o, &rng);
  Solver solver(o.n, o.m);
  Result cold, warm;
  ASSERT_EQ(solver.Solve(p, &cold), Status::kOptimal);
  ASSERT_GT(cold.iterations, 0);
  ASSERT_EQ(solver.Solve(p, WarmStart{}, &warm), Status::kOptimal);
  EXPECT_EQ(cold.iterations, warm.iterations);
  EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-12);
  WarmStart other_size;
  other_size.bounds_active = Eigen::VectorXi::Constant(o.n - 1, -1);
  other_size.rows_active = Eigen::VectorXi::Constant(o.m, 1);
  ASSERT_EQ(solver.Solve(p, other_size, &warm), Status::kOptimal);
  EXPECT_EQ(cold.iterations, warm.iterations);
  EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-12);
}

TEST(QpSolver, MaxIterationsIsReported) {
  std::mt19937 rng(10);
  RandomProblemOptions o;
  o.n = 30;
  o.m = 60;
  o.tight_fraction = 0.0;
  const Problem p = RandomProblem(o, &rng);
  Settings settings;
  settings.max_iterations = 1;
  Solver full(o.n, o.m);
  Result result;
  ASSERT_EQ(full.Solve(p, &result), Status::kOptimal);
  ASSERT_GT(result.iterations, 1) << "test needs a problem with several active constraints";
  Solver limited(o.n, o.m, settings);
  EXPECT_EQ(limited.Solve(p, &result), Status::kMaxIterations);
  EXPECT_EQ(result.x.size(), o.n);
}

TEST(QpKkt, DetectsAWrongSolution) {
  std::mt19937 rng(1);
  RandomProblemOptions o;
  const Problem p = RandomProblem(o, &rng);
  const Result result = SolveChecked(p);
  ASSERT_TRUE(SatisfiesKkt(ComputeKktResiduals(p, result.x, result.y, result.z), 1e-8));
  Eigen::VectorXd x = result.x;
  x(0) += 1e-3;
  EXPECT_FALSE(SatisfiesKkt(ComputeKktResiduals(p, x, result.y, result.z), 1e-8));
  Eigen::VectorXd y = -result.y;
  if (y.lpNorm<Eigen::Infinity>() > 1e-6) {
    EXPECT_FALSE(SatisfiesKkt(ComputeKktResiduals(p, result.x, y, result.z), 1e-8));
  }
}

}  // namespace
}  // namespace tvmpc::qp
