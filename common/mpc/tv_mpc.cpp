#include "common/mpc/tv_mpc.hpp"

#include <chrono>
#include <stdexcept>

#include "common/qp/problem_io.hpp"

namespace tvmpc::mpc {
namespace {

qp::Settings SolverSettings(const TvMpcConfig& config) {
  qp::Settings s;
  s.max_iterations = config.qp_max_iterations;
  return s;
}

bool ValidSchedule(const HorizonSchedule& s, int horizon) {
  if (s.horizon != horizon || !(s.dt_s > 0)) return false;
  for (int k = 0; k < s.horizon; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!s.in_contact[k][leg]) continue;
      if (!(s.mu[k][leg] > 0) || !(s.fz_max_n[k][leg] > 0) ||
          !s.foot_position_world[k][leg].allFinite() || !s.plane_rotation[k][leg].allFinite()) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

State ShiftOrigin(const State& x, const Eigen::Vector3d& origin_world, double mass_kg) {
  State y = x;
  y.segment<3>(kPos) -= origin_world;
  y.segment<3>(kMom) -= mass_kg * origin_world.cross(Eigen::Vector3d(x.segment<3>(kVel)));
  return y;
}

void NormalizeQuaternionInto(const Eigen::Vector4d& hemisphere, State* x) {
  Eigen::Vector4d q = x->segment<4>(kQuat);
  const double norm = q.norm();
  if (norm > 1e-12) q /= norm;
  if (q.dot(hemisphere) < 0) q = -q;
  x->segment<4>(kQuat) = q;
}

TvMpc::TvMpc(const TvMpcConfig& config)
    : config_((ValidateTvMpcConfig(config), config)),
      weights_(config.weights.StateDiagonal()),
      solver_kind_(ResolvedQpSolver(config)) {
  const int max_n = kInputSize * config_.horizon;
  const int max_m = kRowsPerFoot * kNumLegs * config_.horizon;
  if (solver_kind_ == QpSolverKind::kRiccatiIpm) {
    ipm_ = std::make_unique<RiccatiIpm>(config_.horizon);
    warm_forces_.setZero(max_n);
  } else {
    dense_ = std::make_unique<qp::Solver>(max_n, max_m, SolverSettings(config));
  }
  result_.x.setZero(max_n);
  result_.z.setZero(max_n);
  result_.y.setZero(max_m);
  workspace_ = std::make_unique<CondensedQpWorkspace>();
  for (auto& s : workspace_->model.bd) s.resize(kStateSize, kInputSize);
  local_schedule_ = std::make_unique<HorizonSchedule>();
}

qp::Problem* TvMpc::ProblemFor(int n, int m) {
  ++use_counter_;
  CachedProblem* oldest = &problems_[0];
  for (auto& slot : problems_) {
    if (slot.n == n && slot.m == m) {
      slot.last_use = use_counter_;
      return &slot.problem;
    }
    if (slot.last_use < oldest->last_use) oldest = &slot;
  }
  oldest->problem.Resize(n, m);  // allocates: first time this size is met (warm-up)
  oldest->n = n;
  oldest->m = m;
  oldest->last_use = use_counter_;
  return &oldest->problem;
}

PlannerStatus TvMpc::Update(const PlannerInput& input, PlannerOutput* output) {
  const auto start = std::chrono::steady_clock::now();
  const int N = config_.horizon;
  output->horizon = N;
  output->qp_iterations = 0;
  for (int k = 0; k < N; ++k) output->forces[k].setZero();
  auto finish = [&](PlannerStatus status) {
    output->status = status;
    output->solve_time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    return status;
  };

  const MeasuredState& meas = input.measured;
  if (!ValidSchedule(input.schedule, N) || !meas.position_world.allFinite() ||
      !meas.velocity_world.allFinite() || !meas.orientation.coeffs().allFinite() ||
      meas.orientation.norm() < 1e-6 || !meas.omega_world.allFinite()) {
    return finish(PlannerStatus::kInvalidInput);
  }
  for (int n = 0; n <= N; ++n) {
    if (!input.heuristic[n].allFinite() || input.heuristic[n].segment<4>(kQuat).norm() < 1e-6) {
      return finish(PlannerStatus::kInvalidInput);
    }
  }
  const State x0_world = MakeState(config_.body, meas.position_world, meas.velocity_world,
                                   meas.orientation.normalized(), meas.omega_world);

  // Linearization points (eq. 19): previous prediction shifted by one step, heuristic tail;
  // heuristic on restart.
  last_restarted_ = input.restart || !has_previous_;
  for (int n = 0; n <= N; ++n) {
    x_lin_[n] = (last_restarted_ || n == N) ? input.heuristic[n] : previous_prediction_[n + 1];
    NormalizeQuaternionInto(n == 0 ? Eigen::Vector4d(x0_world.segment<4>(kQuat))
                                   : Eigen::Vector4d(x_lin_[n - 1].segment<4>(kQuat)),
                            &x_lin_[n]);
  }
  // Tracking reference: the linearization point (paper), optionally blended with the heuristic.
  const double beta = config_.reference_blend;
  for (int n = 0; n <= N; ++n) {
    x_ref_[n] = x_lin_[n];
    if (beta > 0) {
      State h = input.heuristic[n];
      NormalizeQuaternionInto(x_lin_[n].segment<4>(kQuat), &h);
      x_ref_[n] = (1.0 - beta) * x_lin_[n] + beta * h;
      NormalizeQuaternionInto(x_lin_[n].segment<4>(kQuat), &x_ref_[n]);
    }
  }

  // The QP is built in the world frame translated to the measured CoM: the dynamics are translation
  // invariant, but the cost on L2 is not — about a far-away origin an L2 error is dominated by
  // m (r × v) terms whose lever arm grows with the distance walked, which couples velocity errors
  // into vertical motion (the trunk rose steadily in a forward trot). About the CoM the L2 weight
  // acts on the spin angular momentum, as at the start of a walk.
  const Eigen::Vector3d origin = meas.position_world;
  const double m = config_.body.mass_kg;
  const State x0 = ShiftOrigin(x0_world, origin, m);
  for (int n = 0; n <= N; ++n) {
    x_lin_local_[n] = ShiftOrigin(x_lin_[n], origin, m);
    x_ref_local_[n] = ShiftOrigin(x_ref_[n], origin, m);
  }
  HorizonSchedule& schedule = *local_schedule_;
  schedule = input.schedule;
  for (int k = 0; k < N; ++k) {
    for (auto& p : schedule.foot_position_world[k]) p -= origin;
  }

  int n_vars = 0;
  int n_rows = 0;
  CondensedQpSize(schedule, &n_vars, &n_rows);
  x0_local_ = x0;
  has_built_ = true;
  const bool built = solver_kind_ == QpSolverKind::kRiccatiIpm
                         ? SolveStageWise(schedule, x0, !last_restarted_)
                         : SolveCondensed(schedule, x0, n_vars, n_rows);
  output->qp_iterations = result_.iterations;
  if (!built) {
    has_previous_ = false;
    return finish(PlannerStatus::kInvalidInput);
  }
  if (result_.status != qp::Status::kOptimal) {
    has_previous_ = false;
    return finish(PlannerStatus::kQpFailed);
  }
  RolloutCondensed(schedule, *workspace_, x0, result_.x.head(n_vars), output->forces.data(),
                   output->predicted.data());
  for (int n = 0; n <= N; ++n) {
    output->predicted[n] = ShiftOrigin(output->predicted[n], -origin, m);
    previous_prediction_[n] = output->predicted[n];
  }
  for (int k = 0; k < N; ++k) previous_forces_[k] = output->forces[k];
  has_previous_ = true;
  return finish(PlannerStatus::kOk);
}

bool TvMpc::SolveCondensed(const HorizonSchedule& schedule, const State& x0, int n_vars,
                           int n_rows) {
  qp::Problem* problem = ProblemFor(n_vars, n_rows);
  last_problem_ = problem;
  if (!BuildCondensedQp(config_.body, weights_, config_.weights.force, schedule, x0,
                        x_lin_local_.data(), x_ref_local_.data(), workspace_.get(), problem)) {
    return false;
  }
  dense_->Solve(*problem, &result_);
  return true;
}

bool TvMpc::SolveStageWise(const HorizonSchedule& schedule, const State& x0, bool warm) {
  last_problem_ = nullptr;
  const int N = schedule.horizon;
  for (int k = 1; k <= N; ++k) {
    if (!x_ref_local_[k].allFinite()) return false;
  }
  if (!x0.allFinite() ||
      !DiscretizeHorizon(config_.body, schedule, x_lin_local_.data(), &workspace_->model)) {
    return false;
  }
  // Warm start: the previous plan shifted by one step (eq. 19's guess) for the feet in contact
  // then and now; NaN (no guess: the solver's nominal force) for the others.
  const HorizonModel& model = workspace_->model;
  if (warm) ShiftedForceGuess(schedule, previous_forces_.data(), warm_forces_);
  StageQp qp;
  qp.schedule = &schedule;
  qp.model = &model;
  qp.x0 = x0;
  qp.x_ref = x_ref_local_.data();
  qp.weights = weights_;
  qp.force_weight = config_.weights.force;
  ipm_->Solve(qp, warm ? &warm_forces_ : nullptr, &result_);
  return result_.status != qp::Status::kInvalidInput;
}

bool TvMpc::CondensedQpOfLastUpdate(qp::Problem* problem) const {
  if (!has_built_) return false;
  int n = 0;
  int m = 0;
  CondensedQpSize(*local_schedule_, &n, &m);
  problem->Resize(n, m);
  auto ws = std::make_unique<CondensedQpWorkspace>();
  return BuildCondensedQp(config_.body, weights_, config_.weights.force, *local_schedule_,
                          x0_local_, x_lin_local_.data(), x_ref_local_.data(), ws.get(), problem);
}

void WriteLastQpJson(const TvMpc& mpc, const std::string& path) {
  if (mpc.last_problem() != nullptr) {
    qp::WriteProblemJson(*mpc.last_problem(), path);
    return;
  }
  qp::Problem problem;
  if (!mpc.CondensedQpOfLastUpdate(&problem)) {
    throw std::runtime_error("WriteLastQpJson(" + path + "): the TV-MPC has not built a QP yet");
  }
  qp::WriteProblemJson(problem, path);
}

}  // namespace tvmpc::mpc
