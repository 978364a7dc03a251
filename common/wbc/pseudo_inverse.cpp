#include "common/wbc/pseudo_inverse.hpp"

namespace tvmpc::wbc {

int SymmetricPseudoInverse(const TaskSquare& S, double tolerance, PinvWorkspace& ws, TaskSquare* S_pinv) {
  const int n = static_cast<int>(S.rows());
  S_pinv->setZero(n, n);
  if (n == 0) return 0;
  ws.eigen.compute(S, Eigen::ComputeEigenvectors);
  if (ws.eigen.info() != Eigen::Success) return 0;
  const auto& values = ws.eigen.eigenvalues();
  const auto& vectors = ws.eigen.eigenvectors();
  const double largest = values.cwiseAbs().maxCoeff();
  const double threshold = tolerance * (largest > 0.0 ? largest : 1.0);
  int rank = 0;
  for (int i = 0; i < n; ++i) {
    if (values(i) <= threshold) continue;
    ++rank;
    S_pinv->noalias() += (1.0 / values(i)) * vectors.col(i) * vectors.col(i).transpose();
  }
  return rank;
}

int PseudoInverse(const TaskMatrix& J, double tolerance, PinvWorkspace& ws, TaskInverse* J_pinv) {
  const int rows = static_cast<int>(J.rows());
  ws.gram.resize(rows, rows);
  ws.gram.noalias() = J * J.transpose();
  const int rank = SymmetricPseudoInverse(ws.gram, tolerance, ws, &ws.gram_pinv);
  J_pinv->resize(kNv, rows);
  J_pinv->noalias() = J.transpose() * ws.gram_pinv;
  return rank;
}

int DynamicallyConsistentInverse(const TaskMatrix& J, const SpaceMatrix& A_inv, double tolerance,
                                 PinvWorkspace& ws, TaskInverse* J_bar) {
  const int rows = static_cast<int>(J.rows());
  ws.scaled.resize(kNv, rows);
  ws.scaled.noalias() = A_inv * J.transpose();
  ws.gram.resize(rows, rows);
  ws.gram.noalias() = J * ws.scaled;
  const int rank = SymmetricPseudoInverse(ws.gram, tolerance, ws, &ws.gram_pinv);
  J_bar->resize(kNv, rows);
  J_bar->noalias() = ws.scaled * ws.gram_pinv;
  return rank;
}

}  // namespace tvmpc::wbc
