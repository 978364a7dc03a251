#pragma once
// The time-varying MPC of the paper (eq. 17–28) as a Planner: a real-time-iteration scheme in which
// every Update() linearizes the SRBM around the previous predicted trajectory shifted by one MPC
// step (eq. 19), with the last step taken from the heuristic, condenses the QP and solves it.
//
//   Inputs:  PlannerInput — measured state, horizon schedule (contacts, footholds, plane rotations,
//   μ, f_z,max per
//            foot per step), heuristic x*_H[0..N], restart flag.
//   Outputs: PlannerOutput — forces per step (world frame, zero for swing legs), predicted states
//   x[0..N]
//            (x[0] = measured), status, QP iterations, update time.
//   Failure: invalid input (horizon ≠ config, non-finite data, μ ≤ 0…) → kInvalidInput; QP not
//   optimal →
//            kQpFailed (forces of the failed solve are not published: output forces are zero) and
//            the next Update restarts from the heuristic. Never throws; no allocation after warm-up
//            (see Update()).
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "common/mpc/condensed_qp.hpp"
#include "common/mpc/planner_interface.hpp"
#include "common/mpc/riccati_ipm.hpp"
#include "common/mpc/tv_mpc_config.hpp"
#include "common/qp/solver.hpp"

namespace tvmpc::mpc {

class TvMpc final : public Planner {
 public:
  // Throws std::invalid_argument (ValidateTvMpcConfig) on a bad config. Allocates all workspaces.
  explicit TvMpc(const TvMpcConfig& config);

  // One iteration P_k. Allocation-free once every QP size (number of stance feet over the horizon)
  // met in a gait cycle has been seen: the QP storage is a small cache of problems keyed by size
  // (kProblemCacheSize entries).
  PlannerStatus Update(const PlannerInput& input, PlannerOutput* output) override;
  const char* name() const override { return "tv_mpc"; }

  // Forget the previous solution: the next Update starts from the heuristic (same as
  // input.restart).
  void Reset() { has_previous_ = false; }

  const TvMpcConfig& config() const { return config_; }
  // The solver this planner runs (config.qp_solver, auto resolved by the horizon).
  QpSolverKind solver() const { return solver_kind_; }
  // The condensed QP of the last Update (nullptr before the first one, and always with the
  // riccati_ipm solver, which never forms it): for --dump-qp and tests.
  const qp::Problem* last_problem() const { return last_problem_; }
  // The condensed QP of the last Update, built afresh (either solver): for --dump-qp with the
  // stage-wise solver. Diagnostic path: allocates. False before the first successful build.
  bool CondensedQpOfLastUpdate(qp::Problem* problem) const;
  const qp::Result& last_result() const { return result_; }
  // Linearization points x*_{k−1}[0..N−1] and tracking references x_ref[1..N] of the last Update.
  const std::array<State, kMaxHorizon + 1>& linearization() const { return x_lin_; }
  const std::array<State, kMaxHorizon + 1>& reference() const { return x_ref_; }
  // True when the last Update started from the heuristic (first call, restart, or after a failure).
  bool last_update_restarted() const { return last_restarted_; }

  static constexpr int kProblemCacheSize = 8;

 private:
  qp::Problem* ProblemFor(int n, int m);
  bool SolveCondensed(const HorizonSchedule& schedule, const State& x0, int n_vars, int n_rows);
  bool SolveStageWise(const HorizonSchedule& schedule, const State& x0, bool warm);

  TvMpcConfig config_;
  State weights_;
  QpSolverKind solver_kind_;
  std::unique_ptr<qp::Solver> dense_;  // dense_active_set only
  std::unique_ptr<RiccatiIpm> ipm_;    // riccati_ipm only
  Eigen::VectorXd warm_forces_;        // riccati_ipm: the previous plan shifted by one step
  qp::Result result_;
  std::unique_ptr<CondensedQpWorkspace> workspace_;  // ~200 kB: on the heap, not in the object
  struct CachedProblem {
    int n = -1;
    int m = -1;
    std::uint64_t last_use = 0;
    qp::Problem problem;
  };
  std::array<CachedProblem, kProblemCacheSize> problems_;
  std::uint64_t use_counter_ = 0;
  const qp::Problem* last_problem_ = nullptr;

  bool has_previous_ = false;
  bool has_built_ = false;  // an Update got as far as posing its QP
  State x0_local_ = State::Zero();
  bool last_restarted_ = true;
  std::array<State, kMaxHorizon + 1> previous_prediction_{};
  std::array<Input, kMaxHorizon> previous_forces_{};
  std::array<State, kMaxHorizon + 1> x_lin_{};
  std::array<State, kMaxHorizon + 1> x_ref_{};
  // The same and the schedule in the frame of the QP: world axes, origin at the measured CoM.
  std::array<State, kMaxHorizon + 1> x_lin_local_{};
  std::array<State, kMaxHorizon + 1> x_ref_local_{};
  std::unique_ptr<HorizonSchedule> local_schedule_;
};

// The state with its position and angular momentum expressed about `origin_world` instead of the
// world origin (r − o, L2 − m o × ṙ); ShiftOrigin(x, −o, m) undoes it.
State ShiftOrigin(const State& x, const Eigen::Vector3d& origin_world, double mass_kg);

// Writes the condensed QP of the last Update as JSON (qp::WriteProblemJson format) for the planner
// service's --dump-qp, whichever solver solved it. Setup/diagnostic path, not real time:
// allocates, and throws std::runtime_error naming the file on failure or when no QP has been built
// yet.
void WriteLastQpJson(const TvMpc& mpc, const std::string& path);

// Normalizes the quaternion of x and flips its sign into the hemisphere of `hemisphere` (q·h ≥ 0).
void NormalizeQuaternionInto(const Eigen::Vector4d& hemisphere, State* x);

}  // namespace tvmpc::mpc
