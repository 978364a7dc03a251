#pragma once
// Linearize → discretize → condense: builds the dense QP of eq. (24–28) with swing-foot forces
// eliminated and the per-foot rotated friction pyramids of eq. (15–16). Free functions over a
// preallocated workspace; no allocation once the qp::Problem has the right size, no throw.
//
// QP variables U: for each step k = 0..N−1, the world-frame forces of the legs in contact at k, in
// leg order (3 per stance leg). Rows of A: for each stance leg of each step, 9 rows on the force:
// the 8 faces of the pyramid inside the foot plane's Coulomb cone (common/math/
// friction_pyramid.hpp: a_i · f ≤ 0, 0.9–0.974 μ of tangential capacity in every direction), then
// 0 ≤ p_z ≤ f_z,max for the plane-frame normal force p_z = n · f. μ is the plane's true Coulomb
// coefficient (HorizonSchedule::mu); the pyramid's rule is the only margin.
#include <array>

#include <Eigen/Dense>

#include "common/mpc/horizon_model.hpp"
#include "common/qp/problem.hpp"

namespace tvmpc::mpc {

// Scratch for one horizon; lives in the planner, sized at construction.
struct CondensedQpWorkspace {
  HorizonModel model;                                // Ad_k, reduced Bd_k, cd_k, offsets
  std::array<State, kMaxHorizon + 1> free_response;  // x̄: trajectory with U = 0 (A_qp x0 + C_qp)
  std::array<State, kMaxHorizon + 1> costate;        // λ of the gradient recursion
  std::array<Matrix13, kMaxHorizon + 1> cost_to_go;  // P_m = L + Ad_mᵀ P_{m+1} Ad_m
};

// Number of QP variables / rows a schedule produces (to size the Problem before BuildCondensedQp).
inline void CondensedQpSize(const HorizonSchedule& schedule, int* num_variables, int* num_rows) {
  HorizonSize(schedule, num_variables, num_rows);
}

// Builds the QP for initial state x0, linearization points x_lin[0..N−1] (the model of step n is
// linearized at x_lin[n] with the foot positions of step n) and tracking reference x_ref[1..N]
// (x_ref[0] unused). `problem` must already be Resize()d to CondensedQpSize (checked: returns false
// otherwise, and on NaN input). Cost: Σ_{i=1..N} ‖x_i − x_ref[i]‖²_L + Σ_k ‖u_k‖²_K, so H = 2(B_qpᵀ
// L B_qp + K), g = 2 B_qpᵀ L (x̄ − X*). H and g are built in O(N) 13×13 products plus O(N²)
// (13×13)(13×n_k) products by backward recursions (cost-to-go P and costate λ) instead of forming
// B_qp.
bool BuildCondensedQp(const SrbmParams& params, const State& weights_diagonal, double force_weight,
                      const HorizonSchedule& schedule, const State& x0, const State* x_lin,
                      const State* x_ref, CondensedQpWorkspace* ws, qp::Problem* problem);

// Predicted states x_1..x_N from the discrete models of the last BuildCondensedQp and a QP solution
// `u_qp` (size = num variables); writes the full 12-force inputs (zeros for swing legs) and
// states[0] = x0.
inline void RolloutCondensed(const HorizonSchedule& schedule, const CondensedQpWorkspace& ws,
                             const State& x0, const Eigen::Ref<const Eigen::VectorXd>& u_qp,
                             Input* forces, State* states) {
  RolloutHorizon(schedule, ws.model, x0, u_qp, forces, states);
}

}  // namespace tvmpc::mpc
