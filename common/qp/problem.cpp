#include "common/qp/problem.hpp"

namespace tvmpc::qp {

void Problem::Resize(int n, int m) {
  H.setZero(n, n);
  g.setZero(n);
  A.setZero(m, n);
  lbA.setConstant(m, -kInfinity);
  ubA.setConstant(m, kInfinity);
  lb.setConstant(n, -kInfinity);
  ub.setConstant(n, kInfinity);
}

}  // namespace tvmpc::qp
