#pragma once
// Dense convex QP data:  min ½ xᵀHx + gᵀx  s.t.  lbA ≤ A x ≤ ubA,  lb ≤ x ≤ ub.
// Equality rows have lbA = ubA. ±kInfinity (1e20) or beyond means "no bound".
#include <Eigen/Dense>

namespace tvmpc::qp {

inline constexpr double kInfinity = 1e20;

struct Problem {
  Eigen::MatrixXd H;    // n×n, symmetric positive (semi)definite
  Eigen::VectorXd g;    // n
  Eigen::MatrixXd A;    // m×n (m may be 0)
  Eigen::VectorXd lbA;  // m
  Eigen::VectorXd ubA;  // m
  Eigen::VectorXd lb;   // n
  Eigen::VectorXd ub;   // n

  int num_variables() const { return static_cast<int>(g.size()); }
  int num_constraints() const { return static_cast<int>(A.rows()); }
  // Resize every member for n variables and m rows, with no bounds and zero data.
  void Resize(int n, int m);
};

}  // namespace tvmpc::qp
