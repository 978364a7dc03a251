#include "common/mpc/condensed_qp.hpp"

namespace tvmpc::mpc {

bool BuildCondensedQp(const SrbmParams& params, const State& weights_diagonal, double force_weight,
                      const HorizonSchedule& schedule, const State& x0, const State* x_lin,
                      const State* x_ref, CondensedQpWorkspace* ws, qp::Problem* problem) {
  const int N = schedule.horizon;
  if (N < 1 || N > kMaxHorizon || !(schedule.dt_s > 0) || !x0.allFinite()) return false;
  int n = 0;
  int m = 0;
  CondensedQpSize(schedule, &n, &m);
  if (problem->num_variables() != n || problem->num_constraints() != m || problem->H.rows() != n ||
      problem->H.cols() != n || problem->lb.size() != n || problem->ub.size() != n ||
      problem->lbA.size() != m || problem->ubA.size() != m || problem->A.cols() != n) {
    return false;
  }
  for (int k = 0; k < N; ++k) {
    if (!x_ref[k + 1].allFinite()) return false;
  }
  // Linearize and discretize each step on its reference (eq. 20–23).
  if (!DiscretizeHorizon(params, schedule, x_lin, &ws->model)) return false;
  const HorizonModel& model = ws->model;
  // Free response x̄ = A_qp x0 + C_qp and weighted error e_i = L (x̄_i − x*_i).
  const auto L = weights_diagonal.asDiagonal();
  ws->free_response[0] = x0;
  for (int k = 0; k < N; ++k) {
    ws->free_response[k + 1].noalias() = model.discrete[k].Ad * ws->free_response[k];
    ws->free_response[k + 1] += model.discrete[k].cd;
  }
  // Costate λ_N = e_N, λ_i = e_i + Ad_iᵀ λ_{i+1}; g_k = 2 Bd_kᵀ λ_{k+1}.
  // Cost-to-go P_N = L, P_i = L + Ad_iᵀ P_{i+1} Ad_i.
  ws->costate[N] = L * (ws->free_response[N] - x_ref[N]);
  ws->cost_to_go[N] = weights_diagonal.asDiagonal();
  for (int i = N - 1; i >= 1; --i) {
    ws->costate[i] = L * (ws->free_response[i] - x_ref[i]);
    ws->costate[i].noalias() += model.discrete[i].Ad.transpose() * ws->costate[i + 1];
    Matrix13 PA;
    PA.noalias() = ws->cost_to_go[i + 1] * model.discrete[i].Ad;
    ws->cost_to_go[i] = weights_diagonal.asDiagonal();
    ws->cost_to_go[i].noalias() += model.discrete[i].Ad.transpose() * PA;
  }

  Eigen::MatrixXd& H = problem->H;
  for (int k = 0; k < N; ++k) {
    const int nk = model.var_offset[k + 1] - model.var_offset[k];
    if (nk == 0) continue;
    const int ok = model.var_offset[k];
    problem->g.segment(ok, nk).noalias() = 2.0 * model.bd[k].transpose() * ws->costate[k + 1];
    // T = Φ(k+1←j+1)ᵀ P_{k+1} Bd_k, walked back from j = k; H_jk = 2 Bd_jᵀ T.
    BdReduced T(kStateSize, nk);
    T.noalias() = ws->cost_to_go[k + 1] * model.bd[k];
    H.block(ok, ok, nk, nk).noalias() = 2.0 * model.bd[k].transpose() * T;
    H.block(ok, ok, nk, nk).diagonal().array() += 2.0 * force_weight;
    for (int j = k - 1; j >= 0; --j) {
      BdReduced T_next(kStateSize, nk);
      T_next.noalias() = model.discrete[j + 1].Ad.transpose() * T;
      T = T_next;
      const int nj = model.var_offset[j + 1] - model.var_offset[j];
      if (nj == 0) continue;
      const int oj = model.var_offset[j];
      H.block(oj, ok, nj, nk).noalias() = 2.0 * model.bd[j].transpose() * T;
      H.block(ok, oj, nk, nj) = H.block(oj, ok, nj, nk).transpose();
    }
  }

  // Friction pyramids in each foot's plane (eq. 15–16), inscribed in its Coulomb cone.
  Eigen::Matrix<double, kRowsPerFoot, 3> rows;
  problem->A.setZero();
  problem->lb.setConstant(-qp::kInfinity);
  problem->ub.setConstant(qp::kInfinity);
  for (int k = 0; k < N; ++k) {
    int var = model.var_offset[k];
    int row = model.row_offset[k];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!schedule.in_contact[k][leg]) continue;
      if (!FootConstraintRows(schedule.plane_rotation[k][leg], schedule.mu[k][leg],
                              schedule.fz_max_n[k][leg], &rows)) {
        return false;
      }
      problem->A.block<kRowsPerFoot, 3>(row, var) = rows;
      problem->lbA.segment<math::kFrictionFaces>(row).setConstant(-qp::kInfinity);
      problem->ubA.segment<math::kFrictionFaces>(row).setZero();
      problem->lbA(row + math::kFrictionFaces) = 0.0;
      problem->ubA(row + math::kFrictionFaces) = schedule.fz_max_n[k][leg];
      var += 3;
      row += kRowsPerFoot;
    }
  }
  return problem->H.allFinite() && problem->g.allFinite();
}

}  // namespace tvmpc::mpc
