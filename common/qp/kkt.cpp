#include "common/qp/kkt.hpp"

#include <algorithm>
#include <cmath>

namespace tvmpc::qp {
namespace {

bool HasBound(double bound) { return std::abs(bound) < kInfinity; }

// Contribution of one bounded quantity `value` ∈ [lower, upper] with multiplier `mult` to the
// three residuals (primal violation, sign violation, complementarity).
void AccumulateSide(double value, double lower, double upper, double mult, KktResiduals* out) {
  const bool has_lower = HasBound(lower);
  const bool has_upper = HasBound(upper);
  if (has_lower) out->primal = std::max(out->primal, lower - value);
  if (has_upper) out->primal = std::max(out->primal, value - upper);
  if (mult > 0.0) {
    if (has_upper) {
      out->complementarity = std::max(out->complementarity, mult * std::abs(upper - value));
    } else {
      out->dual = std::max(out->dual, mult);
    }
  } else if (mult < 0.0) {
    if (has_lower) {
      out->complementarity = std::max(out->complementarity, -mult * std::abs(value - lower));
    } else {
      out->dual = std::max(out->dual, -mult);
    }
  }
}

}  // namespace

KktResiduals ComputeKktResiduals(const Problem& problem, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& y, const Eigen::VectorXd& z,
                                 Eigen::Ref<Eigen::VectorXd> scratch) {
  const int n = problem.num_variables();
  const int m = problem.num_constraints();
  eigen_assert(x.size() == n && y.size() == m && z.size() == n);
  eigen_assert(scratch.size() >= n + m);
  KktResiduals out;
  auto grad = scratch.head(n);
  auto ax = scratch.segment(n, m);
  grad.noalias() = problem.H * x;
  out.objective = 0.5 * x.dot(grad) + problem.g.dot(x);
  grad += problem.g + z;
  // Aᵀy and A·x in one pass over the columns of A (it is the largest operand).
  if (m > 0) ax.setZero();
  for (int j = 0; j < n && m > 0; ++j) {
    const auto column = problem.A.col(j);
    grad(j) += column.dot(y);
    ax += x(j) * column;
  }
  out.dual = n > 0 ? grad.lpNorm<Eigen::Infinity>() : 0.0;
  for (int j = 0; j < n; ++j) AccumulateSide(x(j), problem.lb(j), problem.ub(j), z(j), &out);
  for (int i = 0; i < m; ++i) AccumulateSide(ax(i), problem.lbA(i), problem.ubA(i), y(i), &out);
  out.primal = std::max(out.primal, 0.0);
  return out;
}

KktResiduals ComputeKktResiduals(const Problem& problem, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& y, const Eigen::VectorXd& z) {
  Eigen::VectorXd scratch(problem.num_variables() + problem.num_constraints());
  return ComputeKktResiduals(problem, x, y, z, scratch);
}

bool SatisfiesKkt(const KktResiduals& residuals, double tolerance) {
  return residuals.primal <= tolerance && residuals.dual <= tolerance &&
         residuals.complementarity <= tolerance;
}

}  // namespace tvmpc::qp
