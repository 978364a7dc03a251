#pragma once
// Interface of the project's dense convex QP solver (issue 5). The MPC and the WBC code against
// exactly this header; docs/qp.md describes the algorithm.
#include <Eigen/Dense>

#include "common/qp/problem.hpp"

namespace tvmpc::qp {

enum class Status {
  kOptimal,
  kInfeasible,        // no x satisfies the constraints
  kUnbounded,         // H semidefinite and the objective decreases without bound
  kMaxIterations,     // iteration limit reached; x is the last iterate, not an optimum
  kNumericalFailure,  // factorization broke down
  kInvalidInput,      // NaN/inf data, inconsistent sizes, lb > ub, problem larger than workspace
};
const char* ToString(Status status);

struct Settings {
  int max_iterations = 1000;
  double primal_tolerance = 1e-9;  // constraint violation accepted as feasible
  double dual_tolerance = 1e-9;    // multiplier sign violation accepted as optimal
};

struct Result {
  Status status = Status::kInvalidInput;
  Eigen::VectorXd x;       // n: the solution
  Eigen::VectorXd y;       // m: multipliers of the A rows (>0 at upper bound, <0 at lower)
  Eigen::VectorXd z;       // n: multipliers of the variable bounds (same sign convention)
  double objective = 0.0;  // ½ xᵀHx + gᵀx
  int iterations = 0;
  double primal_residual = 0.0;    // max bound/row violation
  double dual_residual = 0.0;      // ‖Hx + g + Aᵀy + z‖∞
  double complementarity = 0.0;    // max |multiplier · slack of its active side|
};

// Warm start: the active set of a previous solve (one entry per bound and per row):
// -1 = at lower bound, +1 = at upper bound, 0 = inactive, 2 = equality.
struct WarmStart {
  Eigen::VectorXi bounds_active;  // n
  Eigen::VectorXi rows_active;    // m
};

// Solver with a workspace sized once for problems up to max_n variables and max_m rows.
// The constructor throws std::invalid_argument for negative sizes or non-positive settings.
// Solve() does not allocate and does not throw; every outcome is a Status in the Result.
class Solver {
 public:
  Solver(int max_n, int max_m, const Settings& settings = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Cold solve. `result` vectors are resized only if their size differs from the problem's
  // (size them once to n, m, n for no allocation).
  Status Solve(const Problem& problem, Result* result);
  // Warm solve from a previous active set (e.g. the last MPC tick). A WarmStart whose sizes
  // differ from the problem's (n bounds, m rows) is ignored: the solve is cold. Entries outside
  // {−1, 0, 1, 2} give kInvalidInput.
  Status Solve(const Problem& problem, const WarmStart& warm, Result* result);
  // The active set at the end of the last solve, for the next warm start.
  const WarmStart& active_set() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace tvmpc::qp
