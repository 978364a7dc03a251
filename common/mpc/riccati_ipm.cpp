#include "common/mpc/riccati_ipm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tvmpc::mpc {
namespace {

// Starting normal force of a foot with no usable guess, as a share of its limit: strictly inside
// the pyramid (every face and both normal-force limits have slack).
constexpr double kNominalNormalShare = 0.3;

}  // namespace

RiccatiIpm::RiccatiIpm(int max_horizon, const RiccatiIpmSettings& settings) : settings_(settings) {
  if (max_horizon < 1 || max_horizon > kMaxHorizon) {
    throw std::invalid_argument("RiccatiIpm: max_horizon must be in [1, " +
                                std::to_string(kMaxHorizon) + "], got " +
                                std::to_string(max_horizon));
  }
  if (settings.max_iterations < 1 || !(settings.tolerance > 0) ||
      !(settings.acceptable_tolerance >= settings.tolerance) || !(settings.initial_mu > 0) ||
      !(settings.warm_start_mu > 0) || !(settings.step_fraction > 0) ||
      !(settings.step_fraction < 1) || !(settings.polish_mu >= 0) ||
      !(settings.polish_tolerance > 0)) {
    throw std::invalid_argument(
        "RiccatiIpm: settings need max_iterations >= 1, positive tolerance and initial mu, and a "
        "step fraction in (0, 1)");
  }
  stages_.resize(static_cast<size_t>(max_horizon));
  for (Stage& st : stages_) {
    st.Bv.setZero(kStateSize, kInputSize);
    st.v.setZero(kInputSize);
    st.ur.setZero(kInputSize);
    st.u.setZero(kInputSize);
    st.du = st.ru = st.rtu = st.kt = st.u;
    st.Rt.setZero(kInputSize, kInputSize);
    st.Kt.setZero(kInputSize, kStateSize);
    st.L.setIdentity(kInputSize, kInputSize);
  }
}

const State& RiccatiIpm::state(int k) const {
  return k == 0 ? x0_ : stages_[static_cast<size_t>(k - 1)].x;
}

bool RiccatiIpm::Setup(const StageQp& qp, const Eigen::VectorXd* initial_forces) {
  const HorizonSchedule& schedule = *qp.schedule;
  const HorizonModel& model = *qp.model;
  N_ = schedule.horizon;
  const int n_total = model.var_offset[N_];
  const bool warm = initial_forces != nullptr && initial_forces->size() >= n_total;
  const double mu0 = warm ? settings_.warm_start_mu : settings_.initial_mu;
  x0_ = qp.x0;
  rows_ = 0;
  Eigen::Matrix<double, kRowsPerFoot, 3> rows;
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    st.nu = model.var_offset[k + 1] - model.var_offset[k];
    st.feet = 0;
    st.u.resize(st.nu);
    int var = model.var_offset[k];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!schedule.in_contact[k][leg]) continue;
      const double fz_max = schedule.fz_max_n[k][leg];
      if (!FootConstraintRows(schedule.plane_rotation[k][leg], schedule.mu[k][leg], fz_max,
                              &rows)) {
        return false;
      }
      const int f = st.feet++;
      FootRows& C = st.C[static_cast<size_t>(f)];
      FootVec& d = st.d[static_cast<size_t>(f)];
      C.topRows<kRowsPerFoot>() = rows;
      C.row(kRowsPerFoot) = -rows.row(math::kFrictionFaces);
      d.setZero();
      d(math::kFrictionFaces) = fz_max;
      // Start strictly inside: the guess if it is, else a normal force along the plane normal.
      Eigen::Vector3d force =
          schedule.plane_rotation[k][leg].col(2) * (kNominalNormalShare * fz_max);
      if (warm) {
        const Eigen::Vector3d guess = initial_forces->segment<3>(var);
        const double margin = 1e-3 * fz_max;
        if (guess.allFinite() && ((d - C * guess).array() > margin).all()) force = guess;
      }
      st.u.segment<3>(3 * f) = force;
      st.s[static_cast<size_t>(f)] = d - C * force;
      st.lam[static_cast<size_t>(f)] = mu0 * st.s[static_cast<size_t>(f)].cwiseInverse();
      rows_ += kFootRows;
      var += 3;
    }
    st.du.resize(st.nu);
    st.ru.resize(st.nu);
    st.rtu.resize(st.nu);
    st.kt.resize(st.nu);
  }
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    const Matrix13& A = model.discrete[k].Ad;
    st.a_nnz = 0;
    for (int j = 0; j < kStateSize; ++j) {
      for (int i = 0; i < kStateSize; ++i) {
        const double v = A(i, j) - (i == j ? 1.0 : 0.0);
        if (v == 0.0) continue;
        const auto e = static_cast<size_t>(st.a_nnz++);
        st.a_row[e] = static_cast<unsigned char>(i);
        st.a_col[e] = static_cast<unsigned char>(j);
        st.a_val[e] = v;
      }
    }
  }
  // States by rollout (dynamics satisfied), multipliers by the adjoint recursion (stationarity in
  // x satisfied): only the force stationarity and complementarity are off at the start.
  const State* x_prev = &x0_;
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    const DiscreteModel& dm = model.discrete[k];
    st.x.noalias() = dm.Ad * *x_prev;
    st.x.noalias() += model.bd[k] * st.u;
    st.x += dm.cd;
    x_prev = &st.x;
  }
  const State two_l = 2.0 * qp.weights;
  for (int k = N_ - 1; k >= 0; --k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    st.pi = two_l.cwiseProduct(st.x - qp.x_ref[k + 1]);
    if (k + 1 < N_) {
      st.pi.noalias() +=
          model.discrete[k + 1].Ad.transpose() * stages_[static_cast<size_t>(k + 1)].pi;
    }
  }
  return qp.x0.allFinite();
}

void RiccatiIpm::ComputeResiduals(const StageQp& qp) {
  const HorizonModel& model = *qp.model;
  const State two_l = 2.0 * qp.weights;
  const double two_k = 2.0 * qp.force_weight;
  primal_ = 0;
  dual_ = 0;
  double comp = 0;
  const State* x_prev = &x0_;
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    const DiscreteModel& dm = model.discrete[k];
    st.rpi.noalias() = dm.Ad * *x_prev;
    st.rpi.noalias() += model.bd[k] * st.u;
    st.rpi += dm.cd - st.x;
    st.rx = two_l.cwiseProduct(st.x - qp.x_ref[k + 1]) - st.pi;
    if (k + 1 < N_) {
      st.rx.noalias() +=
          model.discrete[k + 1].Ad.transpose() * stages_[static_cast<size_t>(k + 1)].pi;
    }
    if (st.nu > 0) {
      st.ru = two_k * st.u;
      st.ru.noalias() += model.bd[k].transpose() * st.pi;
      for (int f = 0; f < st.feet; ++f) {
        const auto i = static_cast<size_t>(f);
        st.ru.segment<3>(3 * f).noalias() += st.C[i].transpose() * st.lam[i];
        st.rs[i] = st.C[i] * st.u.segment<3>(3 * f) + st.s[i] - st.d[i];
        primal_ = std::max(primal_, st.rs[i].cwiseAbs().maxCoeff());
        comp += st.s[i].dot(st.lam[i]);
      }
      dual_ = std::max(dual_, st.ru.cwiseAbs().maxCoeff());
    }
    primal_ = std::max(primal_, st.rpi.cwiseAbs().maxCoeff());
    dual_ = std::max(dual_, st.rx.cwiseAbs().maxCoeff());
    x_prev = &st.x;
  }
  mu_ = rows_ > 0 ? comp / rows_ : 0.0;
}

template <int NU>
bool RiccatiIpm::FactorInputs(Stage* st, const BdReduced& Bd, double two_k, Matrix13* P_prev) {
  using MatB = Eigen::Matrix<double, kStateSize, NU>;
  using MatR = Eigen::Matrix<double, NU, NU>;
  using MatK = Eigen::Matrix<double, NU, kStateSize>;
  const Eigen::Map<const MatB> B(Bd.data());
  // R̃ = 2K I + Σ_f C_fᵀ diag(λ/s) C_f: one 3×3 block per foot.
  MatR Rt = MatR::Zero();
  for (int f = 0; f < NU / 3; ++f) {
    const auto i = static_cast<size_t>(f);
    const FootVec w = st->lam[i].cwiseQuotient(st->s[i]);
    Rt.template block<3, 3>(3 * f, 3 * f).noalias() =
        st->C[i].transpose() * w.asDiagonal() * st->C[i];
  }
  Rt.diagonal().array() += two_k;
  st->Rt.resize(NU, NU);
  Eigen::Map<MatR>(st->Rt.data()) = Rt;
  const MatB PB = st->P * B;
  MatR Re = Rt;
  Re.noalias() += B.transpose() * PB;
  const Eigen::LLT<MatR> llt(Re);
  if (llt.info() != Eigen::Success) return false;
  st->L.resize(NU, NU);
  Eigen::Map<MatR>(st->L.data()) = llt.matrixL();
  // Kt = L⁻¹ Bᵀ P Ad, with Bᵀ P Ad = (P B)ᵀ + (P B)ᵀ (Ad − I) over the nonzeros of Ad − I.
  const MatK G0 = PB.transpose();
  MatK G = G0;
  for (size_t e = 0; e < static_cast<size_t>(st->a_nnz); ++e) {
    G.col(st->a_col[e]) += st->a_val[e] * G0.col(st->a_row[e]);
  }
  llt.matrixL().solveInPlace(G);
  st->Kt.resize(NU, kStateSize);
  Eigen::Map<MatK>(st->Kt.data()) = G;
  if (P_prev != nullptr) P_prev->noalias() -= G.transpose() * G;
  return true;
}

template <int NU>
void RiccatiIpm::BackwardInputs(Stage* st, const BdReduced& Bd) {
  using Vec = Eigen::Matrix<double, NU, 1>;
  using MatR = Eigen::Matrix<double, NU, NU>;
  const Eigen::Map<const Eigen::Matrix<double, kStateSize, NU>> B(Bd.data());
  Vec kt = Eigen::Map<const Vec>(st->rtu.data());
  kt.noalias() += B.transpose() * st->w;
  Eigen::Map<const MatR>(st->L.data()).template triangularView<Eigen::Lower>().solveInPlace(kt);
  Eigen::Map<Vec>(st->kt.data()) = kt;
}

template <int NU>
void RiccatiIpm::ForwardInputs(Stage* st, const BdReduced& Bd, const State& dx_prev) {
  using Vec = Eigen::Matrix<double, NU, 1>;
  using MatR = Eigen::Matrix<double, NU, NU>;
  const Eigen::Map<const Eigen::Matrix<double, kStateSize, NU>> B(Bd.data());
  Vec du = Eigen::Map<const Vec>(st->kt.data());
  du.noalias() += Eigen::Map<const Eigen::Matrix<double, NU, kStateSize>>(st->Kt.data()) * dx_prev;
  Eigen::Map<const MatR>(st->L.data())
      .transpose()
      .template triangularView<Eigen::Upper>()
      .solveInPlace(du);
  du = -du;
  Eigen::Map<Vec>(st->du.data()) = du;
  st->dx.noalias() += B * du;
}

void RiccatiIpm::AdjointCongruence(const Stage& st, Matrix13* out) {
  // P·Ad = P + P·(Ad − I) column by column over the nonzeros of Ad − I, and Adᵀ P Ad = (P Ad)ᵀ Ad
  // (P symmetric) the same way.
  const auto nnz = static_cast<size_t>(st.a_nnz);
  Matrix13 PA = st.P;
  for (size_t e = 0; e < nnz; ++e) PA.col(st.a_col[e]) += st.a_val[e] * st.P.col(st.a_row[e]);
  const Matrix13 PAt = PA.transpose();
  *out = PAt;
  for (size_t e = 0; e < nnz; ++e) out->col(st.a_col[e]) += st.a_val[e] * PAt.col(st.a_row[e]);
}

bool RiccatiIpm::Factor(const StageQp& qp) {
  const HorizonModel& model = *qp.model;
  const double two_k = 2.0 * qp.force_weight;
  const State q_diag = 2.0 * qp.weights;
  stages_[static_cast<size_t>(N_ - 1)].P = q_diag.asDiagonal();
  for (int k = N_ - 1; k >= 0; --k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    // P_k = Q + Adᵀ P Ad − Ktᵀ Kt. P·Ad = P + P·(Ad − I) column by column over the nonzeros, and
    // Adᵀ P Ad = (P Ad)ᵀ Ad (P symmetric) the same way.
    Matrix13* P_prev = k >= 1 ? &stages_[static_cast<size_t>(k - 1)].P : nullptr;
    if (P_prev != nullptr) {
      AdjointCongruence(st, P_prev);
      P_prev->diagonal() += q_diag;
    }
    bool ok = true;
    const BdReduced& B = model.bd[k];
    switch (st.feet) {
      case 0:
        break;
      case 1:
        ok = FactorInputs<3>(&st, B, two_k, P_prev);
        break;
      case 2:
        ok = FactorInputs<6>(&st, B, two_k, P_prev);
        break;
      case 3:
        ok = FactorInputs<9>(&st, B, two_k, P_prev);
        break;
      default:
        ok = FactorInputs<12>(&st, B, two_k, P_prev);
        break;
    }
    if (!ok) return false;
    if (P_prev != nullptr) *P_prev = 0.5 * (*P_prev + P_prev->transpose()).eval();
  }
  return true;
}

void RiccatiIpm::SolveDirection(const StageQp& qp) {
  const HorizonModel& model = *qp.model;
  // Reduced force gradient r̃_u = r_u + Cᵀ (diag(λ/s) r_s − r_c / s).
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    if (st.nu == 0) continue;
    st.rtu = st.ru;
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      const FootVec v = (st.lam[i].cwiseProduct(st.rs[i]) - st.rc[i]).cwiseQuotient(st.s[i]);
      st.rtu.segment<3>(3 * f).noalias() += st.C[i].transpose() * v;
    }
  }
  // Backward: p_N = r_x,N; w = P_{k+1} r_π,k + p_{k+1}; kt = L⁻¹ (r̃_u + Bᵀ w);
  // p_k = r_x,k + Aᵀ w − Ktᵀ kt.
  stages_[static_cast<size_t>(N_ - 1)].p = stages_[static_cast<size_t>(N_ - 1)].rx;
  for (int k = N_ - 1; k >= 0; --k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    st.w.noalias() = st.P * st.rpi;
    st.w += st.p;
    switch (st.feet) {
      case 0:
        break;
      case 1:
        BackwardInputs<3>(&st, model.bd[k]);
        break;
      case 2:
        BackwardInputs<6>(&st, model.bd[k]);
        break;
      case 3:
        BackwardInputs<9>(&st, model.bd[k]);
        break;
      default:
        BackwardInputs<12>(&st, model.bd[k]);
        break;
    }
    if (k >= 1) {
      Stage& prev = stages_[static_cast<size_t>(k - 1)];
      prev.p = prev.rx;
      prev.p.noalias() += model.discrete[k].Ad.transpose() * st.w;
      if (st.nu > 0) prev.p.noalias() -= st.Kt.transpose() * st.kt;
    }
  }
  // Forward: Δu = −L⁻ᵀ (Kt Δx + kt), Δx' = A Δx + B Δu + r_π, Δπ' = P' Δx' + p'.
  State dx_prev = State::Zero();
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    st.dx.noalias() = model.discrete[k].Ad * dx_prev;
    st.dx += st.rpi;
    switch (st.feet) {
      case 0:
        break;
      case 1:
        ForwardInputs<3>(&st, model.bd[k], dx_prev);
        break;
      case 2:
        ForwardInputs<6>(&st, model.bd[k], dx_prev);
        break;
      case 3:
        ForwardInputs<9>(&st, model.bd[k], dx_prev);
        break;
      default:
        ForwardInputs<12>(&st, model.bd[k], dx_prev);
        break;
    }
    if (st.nu > 0) {
      for (int f = 0; f < st.feet; ++f) {
        const auto i = static_cast<size_t>(f);
        st.ds[i] = -st.rs[i] - st.C[i] * st.du.segment<3>(3 * f);
        st.dlam[i] = -(st.lam[i].cwiseProduct(st.ds[i]) + st.rc[i]).cwiseQuotient(st.s[i]);
      }
    }
    st.dpi.noalias() = st.P * st.dx;
    st.dpi += st.p;
    dx_prev = st.dx;
  }
}

double RiccatiIpm::MaxStep() const {
  double alpha = 1.0;
  for (int k = 0; k < N_; ++k) {
    const Stage& st = stages_[static_cast<size_t>(k)];
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      for (int r = 0; r < kFootRows; ++r) {
        if (st.ds[i](r) < 0) alpha = std::min(alpha, -st.s[i](r) / st.ds[i](r));
        if (st.dlam[i](r) < 0) alpha = std::min(alpha, -st.lam[i](r) / st.dlam[i](r));
      }
    }
  }
  return alpha;
}

double RiccatiIpm::Complementarity(double alpha) const {
  double sum = 0;
  for (int k = 0; k < N_; ++k) {
    const Stage& st = stages_[static_cast<size_t>(k)];
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      sum += (st.s[i] + alpha * st.ds[i]).dot(st.lam[i] + alpha * st.dlam[i]);
    }
  }
  return rows_ > 0 ? sum / rows_ : 0.0;
}

void RiccatiIpm::WriteResult(const StageQp& qp, int iterations, qp::Status status,
                             qp::Result* result) {
  const HorizonModel& model = *qp.model;
  const int n = model.var_offset[N_];
  const int m = model.row_offset[N_];
  if (result->x.size() != n) result->x.resize(n);
  if (result->z.size() != n) result->z.resize(n);
  if (result->y.size() != m) result->y.resize(m);
  result->z.setZero();
  double objective = 0;
  for (int k = 0; k < N_; ++k) {
    const Stage& st = stages_[static_cast<size_t>(k)];
    const State e = st.x - qp.x_ref[k + 1];
    objective += e.dot(qp.weights.cwiseProduct(e));
    if (st.nu == 0) continue;
    objective += qp.force_weight * st.u.squaredNorm();
    result->x.segment(model.var_offset[k], st.nu) = st.u;
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      const int row = model.row_offset[k] + kRowsPerFoot * f;
      result->y.segment<math::kFrictionFaces>(row) = st.lam[i].head<math::kFrictionFaces>();
      result->y(row + math::kFrictionFaces) =
          st.lam[i](math::kFrictionFaces) - st.lam[i](kRowsPerFoot);
    }
  }
  result->objective = objective;
  result->iterations = iterations;
  result->status = status;
  result->primal_residual = primal_;
  result->dual_residual = dual_;
  result->complementarity = mu_;
}

bool RiccatiIpm::Polish(const StageQp& qp) {
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      for (int row = 0; row < kFootRows; ++row) {
        st.active[i][static_cast<size_t>(row)] = st.lam[i](row) > st.s[i](row);
      }
    }
  }
  // A row the guess missed shows as a violated inactive row (add it) or a negative multiplier
  // (drop it): a few rounds of that primal-dual active-set correction, then give up.
  for (int round = 0; round < kPolishRounds; ++round) {
    const PolishOutcome outcome = PolishOnActiveSet(qp);
    if (outcome == PolishOutcome::kAccepted) return true;
    if (outcome == PolishOutcome::kFailed) return false;
  }
  return false;
}

RiccatiIpm::PolishOutcome RiccatiIpm::PolishOnActiveSet(const StageQp& qp) {
  const HorizonModel& model = *qp.model;
  const double two_k = 2.0 * qp.force_weight;
  const State q_diag = 2.0 * qp.weights;
  const double tol = settings_.polish_tolerance;
  using ActiveRows = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kFootRows, 3>;
  using ActiveVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kFootRows, 1>;
  // Each foot's active rows C_a f = d_a: particular solution f_p and null-space basis Z.
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    st.nv = 0;
    st.cp = model.discrete[k].cd;
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      ActiveRows Ca(0, 3);
      ActiveVec da(0);
      int r = 0;
      for (int row = 0; row < kFootRows; ++row) {
        if (!st.active[i][static_cast<size_t>(row)]) continue;
        Ca.conservativeResize(r + 1, 3);
        da.conservativeResize(r + 1);
        Ca.row(r) = st.C[i].row(row);
        da(r) = st.d[i](row);
        ++r;
      }
      if (r == 0) {
        st.Z[i].setIdentity();
        st.fp[i].setZero();
        st.nz[i] = 3;
      } else {
        const Eigen::JacobiSVD<ActiveRows> svd(Ca, Eigen::ComputeFullV | Eigen::ComputeThinU);
        const double smax = svd.singularValues()(0);
        int rank = 0;
        for (int j = 0; j < svd.singularValues().size(); ++j) {
          rank += svd.singularValues()(j) > 1e-9 * smax ? 1 : 0;
        }
        st.nz[i] = 3 - rank;
        st.Z[i].leftCols(3 - rank) = svd.matrixV().rightCols(3 - rank);
        st.fp[i] = svd.solve(da);
      }
      st.nv += st.nz[i];
    }
    // B_v = Bd Z (block-diagonal Z), c' = cd + Bd U_p, r_v = 2K Zᵀ U_p.
    st.Bv.resize(kStateSize, st.nv);
    st.v.resize(st.nv);
    st.ur.resize(st.nv);
    int col = 0;
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      const auto Bf = model.bd[k].middleCols<3>(3 * f);
      st.cp.noalias() += Bf * st.fp[i];
      const int nz = st.nz[i];
      st.Bv.middleCols(col, nz).noalias() = Bf * st.Z[i].leftCols(nz);
      st.ur.segment(col, nz).noalias() = two_k * st.Z[i].leftCols(nz).transpose() * st.fp[i];
      col += nz;
    }
  }
  // Riccati on min Σ ½xᵀQx + qᵀx + ½vᵀ(2K I)v + r_vᵀv s.t. x' = A x + B_v v + c' (Z orthonormal,
  // so ZᵀZ = I). P_N = Q, p_N = q_N = −Q x*_N.
  Stage& last = stages_[static_cast<size_t>(N_ - 1)];
  last.P = q_diag.asDiagonal();
  last.p = -q_diag.cwiseProduct(qp.x_ref[N_]);
  for (int k = N_ - 1; k >= 0; --k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    const Matrix13& A = model.discrete[k].Ad;
    st.w.noalias() = st.P * st.cp;
    st.w += st.p;
    if (st.nv > 0) {
      BdReduced PB(kStateSize, st.nv);
      PB.noalias() = st.P.lazyProduct(st.Bv);
      InputMat Re(st.nv, st.nv);
      Re.noalias() = st.Bv.transpose().lazyProduct(PB);
      Re.diagonal().array() += two_k;
      const Eigen::LLT<InputMat> llt(Re);
      if (llt.info() != Eigen::Success) return PolishOutcome::kFailed;
      st.L = llt.matrixL();
      st.Kt = PB.transpose();  // (P B_v)ᵀ Ad = (P B_v)ᵀ + (P B_v)ᵀ (Ad − I)
      for (size_t e = 0; e < static_cast<size_t>(st.a_nnz); ++e) {
        st.Kt.col(st.a_col[e]) += st.a_val[e] * PB.row(st.a_row[e]).transpose();
      }
      llt.matrixL().solveInPlace(st.Kt);
      st.kt = st.ur;
      st.kt.noalias() += st.Bv.transpose() * st.w;
      llt.matrixL().solveInPlace(st.kt);
    }
    if (k >= 1) {
      Stage& prev = stages_[static_cast<size_t>(k - 1)];
      AdjointCongruence(st, &prev.P);
      prev.P.diagonal() += q_diag;
      prev.p = -q_diag.cwiseProduct(qp.x_ref[k]);
      prev.p.noalias() += A.transpose() * st.w;
      if (st.nv > 0) {
        prev.P.noalias() -= st.Kt.transpose().lazyProduct(st.Kt);
        prev.p.noalias() -= st.Kt.transpose() * st.kt;
      }
      prev.P = 0.5 * (prev.P + prev.P.transpose()).eval();
    }
  }
  // Forward: v = −L⁻ᵀ (Kt x + kt), x' = A x + B_v v + c', π' = P' x' + p'; candidate (u, x, π)
  // into (du, dx, dpi) so a rejected polish leaves the iterate as it was.
  const State* x_prev = &x0_;
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    st.dx.noalias() = model.discrete[k].Ad * *x_prev;
    st.dx += st.cp;
    st.du.resize(st.nu);
    if (st.nv > 0) {
      st.v = st.kt;
      st.v.noalias() += st.Kt * *x_prev;
      st.L.triangularView<Eigen::Lower>().transpose().solveInPlace(st.v);
      st.v = -st.v;
      st.dx.noalias() += st.Bv * st.v;
    }
    int col = 0;
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      const int nz = st.nz[i];
      st.du.segment<3>(3 * f) = st.fp[i];
      if (nz > 0) st.du.segment<3>(3 * f).noalias() += st.Z[i].leftCols(nz) * st.v.segment(col, nz);
      col += nz;
    }
    st.dpi.noalias() = st.P * st.dx;
    st.dpi += st.p;
    x_prev = &st.dx;
  }
  // KKT check: inactive rows feasible; active multipliers from C_aᵀ λ_a = −(2K f + Bᵀπ)_f ≥ 0.
  int changed = 0;
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    if (st.nu == 0) continue;
    InputVec g = two_k * st.du;
    g.noalias() += model.bd[k].transpose() * st.dpi;
    const double g_scale = 1.0 + g.cwiseAbs().maxCoeff();
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      auto& active = st.active[i];
      const Eigen::Vector3d force = st.du.segment<3>(3 * f);
      const FootVec slack = st.d[i] - st.C[i] * force;
      const double f_scale = 1.0 + st.d[i].cwiseAbs().maxCoeff();
      ActiveRows CaT_rows(0, 3);
      ActiveVec la(0);
      int r = 0;
      for (int row = 0; row < kFootRows; ++row) {
        const auto ri = static_cast<size_t>(row);
        if (active[ri]) {
          CaT_rows.conservativeResize(r + 1, 3);
          la.conservativeResize(r + 1);
          CaT_rows.row(r) = st.C[i].row(row);
          la(r++) = st.lam[i](row);
        } else if (slack(row) < -tol * f_scale) {
          active[ri] = true;
          ++changed;
        }
      }
      st.dlam[i].setZero();
      st.ds[i] = slack.cwiseMax(0.0);
      if (r == 0) continue;
      // Multipliers: the interior point's, moved least onto C_aᵀ λ_a = −g_f (at a cone apex more
      // rows than directions are active, and the minimum-norm solution alone may be negative).
      const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kFootRows> CaT = CaT_rows.transpose();
      const Eigen::Vector3d gf = g.segment<3>(3 * f);
      const Eigen::Vector3d miss = CaT * la + gf;
      la -= CaT.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(miss);
      if ((CaT * la + gf).cwiseAbs().maxCoeff() > tol * g_scale) return PolishOutcome::kFailed;
      int a = 0;
      for (int row = 0; row < kFootRows; ++row) {
        const auto ri = static_cast<size_t>(row);
        if (!active[ri]) continue;
        const double l = la(a++);
        if (l < -tol * g_scale) {
          active[ri] = false;
          ++changed;
        }
        st.dlam[i](row) = std::max(0.0, l);
        st.ds[i](row) = 0.0;
      }
    }
  }
  // A guess off by more than a few rows is not worth correcting row by row (each round costs a
  // factorization): the interior point goes on instead.
  if (changed > std::max(kPolishMaxChanges, rows_ / 50)) return PolishOutcome::kFailed;
  if (changed > 0) return PolishOutcome::kRetry;
  // Accepted: the polished point becomes the iterate.
  for (int k = 0; k < N_; ++k) {
    Stage& st = stages_[static_cast<size_t>(k)];
    st.x = st.dx;
    st.pi = st.dpi;
    st.u = st.du;
    for (int f = 0; f < st.feet; ++f) {
      const auto i = static_cast<size_t>(f);
      st.s[i] = st.ds[i];
      st.lam[i] = st.dlam[i];
    }
  }
  return PolishOutcome::kAccepted;
}

qp::Status RiccatiIpm::Solve(const StageQp& qp, const Eigen::VectorXd* initial_forces,
                             qp::Result* result) {
  if (qp.schedule == nullptr || qp.model == nullptr || qp.x_ref == nullptr ||
      qp.schedule->horizon < 1 || qp.schedule->horizon > max_horizon() ||
      qp.model->horizon != qp.schedule->horizon || !(qp.force_weight > 0) ||
      !qp.weights.allFinite() || (qp.weights.array() < 0).any()) {
    result->status = qp::Status::kInvalidInput;
    result->iterations = 0;
    return result->status;
  }
  if (!Setup(qp, initial_forces)) {
    N_ = std::max(N_, 1);
    result->status = qp::Status::kInvalidInput;
    result->iterations = 0;
    return result->status;
  }
  const double tol = settings_.tolerance;
  polished_ = false;
  double polish_below = settings_.polish_mu;
  int polish_attempts = 0;
  auto finish = [&](int iterations, qp::Status failure) {
    const double ok = settings_.acceptable_tolerance;
    const bool acceptable = std::isfinite(primal_) && std::isfinite(dual_) && std::isfinite(mu_) &&
                            primal_ <= ok && dual_ <= ok && mu_ <= ok;
    WriteResult(qp, iterations, acceptable ? qp::Status::kOptimal : failure, result);
    return result->status;
  };
  for (int it = 0; it < settings_.max_iterations; ++it) {
    ComputeResiduals(qp);
    if (!std::isfinite(primal_) || !std::isfinite(dual_) || !std::isfinite(mu_)) {
      return finish(it, qp::Status::kNumericalFailure);
    }
    if (primal_ <= tol && dual_ <= tol && mu_ <= tol) {
      WriteResult(qp, it, qp::Status::kOptimal, result);
      return result->status;
    }
    if (mu_ <= polish_below) {
      if (Polish(qp)) {
        polished_ = true;
        ComputeResiduals(qp);
        WriteResult(qp, it, qp::Status::kOptimal, result);
        return result->status;
      }
      // A failed polish is tried once more only near the end, where the active set is plain and
      // one recursion replaces the last interior-point iterations.
      polish_below = ++polish_attempts >= kPolishAttempts ? 0.0 : kFinalPolishMu;
    }
    if (!Factor(qp)) return finish(it, qp::Status::kNumericalFailure);
    // Predictor (affine scaling): r_c = s ∘ λ.
    for (int k = 0; k < N_; ++k) {
      Stage& st = stages_[static_cast<size_t>(k)];
      for (int f = 0; f < st.feet; ++f) {
        const auto i = static_cast<size_t>(f);
        st.rc[i] = st.s[i].cwiseProduct(st.lam[i]);
      }
    }
    SolveDirection(qp);
    const double alpha_aff = MaxStep();
    const double mu_aff = Complementarity(alpha_aff);
    const double ratio = mu_ > 0 ? mu_aff / mu_ : 0.0;
    const double sigma_mu = ratio * ratio * ratio * mu_;
    // Corrector: r_c = s ∘ λ + Δs_aff ∘ Δλ_aff − σ μ.
    for (int k = 0; k < N_; ++k) {
      Stage& st = stages_[static_cast<size_t>(k)];
      for (int f = 0; f < st.feet; ++f) {
        const auto i = static_cast<size_t>(f);
        st.rc[i] = st.s[i].cwiseProduct(st.lam[i]) + st.ds[i].cwiseProduct(st.dlam[i]);
        st.rc[i].array() -= sigma_mu;
      }
    }
    SolveDirection(qp);
    const double alpha = std::min(1.0, settings_.step_fraction * MaxStep());
    if (!(alpha > 1e-12)) return finish(it, qp::Status::kNumericalFailure);
    for (int k = 0; k < N_; ++k) {
      Stage& st = stages_[static_cast<size_t>(k)];
      st.x += alpha * st.dx;
      st.pi += alpha * st.dpi;
      if (st.nu == 0) continue;
      st.u += alpha * st.du;
      for (int f = 0; f < st.feet; ++f) {
        const auto i = static_cast<size_t>(f);
        st.s[i] += alpha * st.ds[i];
        st.lam[i] += alpha * st.dlam[i];
      }
    }
  }
  ComputeResiduals(qp);
  return finish(settings_.max_iterations, qp::Status::kMaxIterations);
}

}  // namespace tvmpc::mpc
