#include "common/qp/tests/random_problems.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace tvmpc::qp::testing {

Eigen::MatrixXd RandomGaussianMatrix(int rows, int cols, std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) M(i, j) = normal(*rng);
  }
  return M;
}

Problem RandomProblem(const RandomProblemOptions& o, std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = o.n;
  const int m = o.m;
  Problem p;
  p.Resize(n, m);
  const Eigen::MatrixXd M = RandomGaussianMatrix(n, n, rng);
  p.H = M.transpose() * M / n + Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd x_feas(n);
  for (int j = 0; j < n; ++j) x_feas(j) = normal(*rng);
  for (int j = 0; j < n; ++j) p.g(j) = 3.0 * normal(*rng);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) p.A(i, j) = unit(*rng) < 0.5 ? normal(*rng) : 0.0;
    p.A(i, i % n) += 1.0;  // no empty rows
  }
  for (int d = 0; d < o.duplicated_rows && d < m - 1; ++d) {
    const int target = m - 1 - d;
    const int source = static_cast<int>(unit(*rng) * target);
    p.A.row(target) = p.A.row(source);
  }
  const Eigen::VectorXd ax = p.A * x_feas;
  for (int i = 0; i < m; ++i) {
    if (i < o.num_equalities) {
      p.lbA(i) = p.ubA(i) = ax(i);
      continue;
    }
    const double kind = unit(*rng);
    const double lo_gap = unit(*rng) < o.tight_fraction ? 0.0 : unit(*rng);
    const double hi_gap = unit(*rng) < o.tight_fraction ? 0.0 : unit(*rng);
    if (kind < 0.4) {
      p.lbA(i) = ax(i) - lo_gap;
    } else if (kind < 0.7) {
      p.ubA(i) = ax(i) + hi_gap;
    } else {
      p.lbA(i) = ax(i) - lo_gap;
      p.ubA(i) = ax(i) + hi_gap + 1e-3;
    }
  }
  // Duplicated rows keep the bounds of their source row so that they are consistent copies.
  for (int d = 0; d < o.duplicated_rows && d < m - 1; ++d) {
    const int target = m - 1 - d;
    for (int i = 0; i < target; ++i) {
      if (p.A.row(i) == p.A.row(target)) {
        p.lbA(target) = p.lbA(i);
        p.ubA(target) = p.ubA(i);
        break;
      }
    }
  }
  for (int j = 0; j < n; ++j) {
    if (unit(*rng) < o.bound_fraction) {
      p.lb(j) = x_feas(j) - unit(*rng);
      p.ub(j) = x_feas(j) + unit(*rng);
    }
  }
  for (int f = 0; f < o.num_fixed && f < n; ++f) {
    const int j = (f * 7) % n;
    p.lb(j) = p.ub(j) = x_feas(j);
  }
  return p;
}

double BruteForceOptimum(const Problem& p, double tolerance) {
  const int n = p.num_variables();
  const int m = p.num_constraints();
  const int items = n + m;
  // Each item: 0 inactive, 1 lower side active, 2 upper side active.
  long long combos = 1;
  for (int k = 0; k < items; ++k) combos *= 3;
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> choice(static_cast<size_t>(items));
  for (long long c = 0; c < combos; ++c) {
    long long rest = c;
    int active = 0;
    bool valid = true;
    for (int k = 0; k < items; ++k) {
      choice[static_cast<size_t>(k)] = static_cast<int>(rest % 3);
      rest /= 3;
      if (choice[static_cast<size_t>(k)] == 0) continue;
      const bool lower = choice[static_cast<size_t>(k)] == 1;
      const double bound = k < n ? (lower ? p.lb(k) : p.ub(k))
                                 : (lower ? p.lbA(k - n) : p.ubA(k - n));
      if (std::abs(bound) >= kInfinity) valid = false;
      ++active;
    }
    if (!valid || active > n) continue;
    Eigen::MatrixXd C(active, n);
    Eigen::VectorXd d(active);
    int r = 0;
    for (int k = 0; k < items; ++k) {
      const int s = choice[static_cast<size_t>(k)];
      if (s == 0) continue;
      const bool lower = s == 1;
      if (k < n) {
        C.row(r).setZero();
        C(r, k) = 1.0;
        d(r) = lower ? p.lb(k) : p.ub(k);
      } else {
        C.row(r) = p.A.row(k - n);
        d(r) = lower ? p.lbA(k - n) : p.ubA(k - n);
      }
      ++r;
    }
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + active, n + active);
    K.topLeftCorner(n, n) = p.H;
    K.topRightCorner(n, active) = C.transpose();
    K.bottomLeftCorner(active, n) = C;
    Eigen::VectorXd rhs(n + active);
    rhs << -p.g, d;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (lu.rank() < n + active) continue;  // dependent active rows: covered by another subset
    const Eigen::VectorXd x = lu.solve(rhs).head(n);
    bool feasible = true;
    for (int j = 0; j < n && feasible; ++j) {
      feasible = x(j) >= p.lb(j) - tolerance && x(j) <= p.ub(j) + tolerance;
    }
    const Eigen::VectorXd ax = p.A * x;
    for (int i = 0; i < m && feasible; ++i) {
      feasible = ax(i) >= p.lbA(i) - tolerance && ax(i) <= p.ubA(i) + tolerance;
    }
    if (!feasible) continue;
    best = std::min(best, 0.5 * x.dot(p.H * x) + p.g.dot(x));
  }
  return best;
}

}  // namespace tvmpc::qp::testing
