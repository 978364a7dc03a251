#pragma once
// Allocation-free pseudo-inverses for task Jacobians of up to kMaxContactRows (12) rows and kNv
// (18) columns, used by the task-priority stacks of KinWBC (docs/wbc.md):
//   plain                 J+  = J^T (J J^T)+
//   dynamically consistent Jbar = A^-1 J^T (J A^-1 J^T)+
// (.)+ of the small symmetric matrix is computed from its eigen-decomposition, discarding
// eigenvalues below tolerance * largest, so rank-deficient Jacobians are handled exactly.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "common/wbc/wbc_types.hpp"

namespace tvmpc::wbc {

using TaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, kNv, Eigen::ColMajor, kMaxContactRows, kNv>;
using TaskInverse = Eigen::Matrix<double, kNv, Eigen::Dynamic, Eigen::ColMajor, kNv, kMaxContactRows>;
using TaskSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxContactRows,
                                 kMaxContactRows>;
using TaskVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxContactRows, 1>;
using SpaceMatrix = Eigen::Matrix<double, kNv, kNv>;

// Scratch for the pseudo-inverses (the eigen solver's storage is fixed-size).
struct PinvWorkspace {
  TaskSquare gram;
  TaskSquare gram_pinv;
  TaskInverse scaled;
  Eigen::SelfAdjointEigenSolver<TaskSquare> eigen;
};

// S+ of a symmetric positive semidefinite S (rows <= 12). Returns the numerical rank.
int SymmetricPseudoInverse(const TaskSquare& S, double tolerance, PinvWorkspace& ws, TaskSquare* S_pinv);
// J+ = J^T (J J^T)+.  Returns the rank of J.
int PseudoInverse(const TaskMatrix& J, double tolerance, PinvWorkspace& ws, TaskInverse* J_pinv);
// Jbar = A^-1 J^T (J A^-1 J^T)+ for the inverse mass matrix A_inv. Returns the rank of J.
int DynamicallyConsistentInverse(const TaskMatrix& J, const SpaceMatrix& A_inv, double tolerance,
                                 PinvWorkspace& ws, TaskInverse* J_bar);

}  // namespace tvmpc::wbc
