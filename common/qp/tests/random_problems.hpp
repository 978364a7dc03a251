#pragma once
// Seeded random QP generators for the solver tests. Every generated problem is feasible by
// construction (a known point x_feas satisfies all constraints) unless stated otherwise.
#include <random>

#include "common/qp/problem.hpp"

namespace tvmpc::qp::testing {

struct RandomProblemOptions {
  int n = 10;
  int m = 10;
  int num_equalities = 0;     // the first rows become equalities at x_feas
  double bound_fraction = 0.5;  // fraction of variables with finite bounds
  double tight_fraction = 0.3;  // fraction of row sides placed exactly at x_feas
  int num_fixed = 0;            // variables with lb = ub
  int duplicated_rows = 0;      // copies of earlier rows appended in place of the last rows
};

// rows×cols matrix of independent standard normal entries.
Eigen::MatrixXd RandomGaussianMatrix(int rows, int cols, std::mt19937* rng);

// H = MᵀM/n + I (condition ≲ 10), g so that the unconstrained minimum is pulled out of the
// feasible set, rows with one or two finite sides around A·x_feas.
Problem RandomProblem(const RandomProblemOptions& options, std::mt19937* rng);

// Minimises the small strictly convex problem by enumerating every choice of active sides
// (each bound and row: inactive / lower / upper) and solving the equality-constrained KKT system;
// returns the smallest objective among primal-feasible candidates (within `tolerance`), or
// +infinity if none is feasible. Exponential: only for n + m ≤ 8.
double BruteForceOptimum(const Problem& problem, double tolerance);

}  // namespace tvmpc::qp::testing
