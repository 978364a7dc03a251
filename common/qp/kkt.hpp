#pragma once
// Independent KKT check of a candidate primal-dual point of a qp::Problem. It reads only the
// problem data and (x, y, z) — nothing of the solver — so tests of the solver, the MPC and the WBC
// use it to judge a solution. Sign convention as in qp::Result: Hx + g + Aᵀy + z = 0, a multiplier
// is > 0 when its upper side is active and < 0 when its lower side is active.
#include <Eigen/Dense>

#include "common/qp/problem.hpp"

namespace tvmpc::qp {

struct KktResiduals {
  double primal = 0.0;           // max violation of lb ≤ x ≤ ub and lbA ≤ Ax ≤ ubA
  double dual = 0.0;             // max(‖Hx + g + Aᵀy + z‖∞, multiplier-sign violation)
  double complementarity = 0.0;  // max |multiplier| · |slack of the side its sign selects|
  double objective = 0.0;        // ½ xᵀHx + gᵀx
};

// Residuals of (x, y, z). A multiplier pushing on a side with no bound (±kInfinity) counts fully
// as a sign violation in `dual`. `scratch` needs at least n + m entries (its first n + m are
// overwritten); with it the function does not allocate. Sizes must match the problem (checked
// with eigen_assert only).
KktResiduals ComputeKktResiduals(const Problem& problem, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& y, const Eigen::VectorXd& z,
                                 Eigen::Ref<Eigen::VectorXd> scratch);
// Convenience overload that allocates its scratch.
KktResiduals ComputeKktResiduals(const Problem& problem, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& y, const Eigen::VectorXd& z);

// True when primal, dual and complementarity residuals are all ≤ tolerance.
bool SatisfiesKkt(const KktResiduals& residuals, double tolerance);

}  // namespace tvmpc::qp
