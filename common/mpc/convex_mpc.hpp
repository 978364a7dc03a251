#pragma once
// Baseline planner: MIT's convex MPC (Di Carlo et al. 2018, the paper's [16]) behind the Planner interface, so the
// planner service can run it instead of the time-varying MPC on the same inputs.
//
// Model (12 states, x = [Θ = (roll, pitch, yaw) ZYX, p, ω (world), v], all world frame):
//   Θ̇ = Rz(ψ)ᵀ ω,  ṗ = v,  ω̇ = I_W⁻¹ Σ [r_i]× f_i,  v̇ = Σ f_i / m + g,   I_W = Rz(ψ) I_B Rz(ψ)ᵀ,
// linearized at the measured yaw ψ only (roll and pitch taken as small) and held over the horizon; r_i = foot i at
// step n minus the reference CoM at step n. A² = 0 for this A, so the zero-order hold is exact in closed form:
// Ad = I + A dt, Bd = B dt + A B dt²/2, cd = c dt + A c dt²/2.
// QP: condensed over the stance-foot forces only (swing feet have no variables), cost
// Σ_{i=1..N} ‖x_i − x*_i‖²_Q + α Σ ‖f‖², friction pyramid about WORLD z (|f_x|, |f_y| ≤ μ f_z, 0 ≤ f_z ≤ f_z,max, μ
// and f_z,max from the schedule; the plane rotations are ignored, as in [16]).
//
// Reference (as MIT's locomotion controller builds it around the MPC): the heuristic x*_H gives the commanded motion
// from the measured state; three pieces of state kept across updates add feedback it lacks, each reset by
// `input.restart`, on the first update and after a failed one:
// - a world desired position (x, y) integrated from the reference velocity, kept within max_position_error_m of
//   the heuristic's start (the measured position while walking), so velocity errors are corrected in position;
// - a desired yaw integrated from the reference yaw rate, kept within max_yaw_error_rad: a heading hold;
// - a roll/pitch offset integrating the tilt error (gain tilt_integral_gain_per_s, clamped to
//   max_tilt_compensation_rad; it integrates only while some foot swings within the horizon, so a four-foot
//   stand, which MIT's weights balance well, does not wind it up on a push), added to the reference: the steady tilt that MIT's weights (roll/pitch 0.25)
//   otherwise leave under an unmodelled torque (e.g. touchdown impacts) is integrated away.
// All three shift the reference at every horizon step by the same amount; 0 disables each.
//
// Interface conversion: the 13-state reference x* = (r, ṙ, L2, q) becomes (Θ(q), r, ω = I(q)⁻¹(L2 − m r × ṙ), ṙ)
// with the same lumped body as the time-varying MPC, yaw unwrapped to stay continuous from the measured yaw; the
// prediction is converted back (q from Θ, L2 = I(q) ω + m r × ṙ).
//
// Failure: invalid input → kInvalidInput, QP not optimal → kQpFailed; forces are zero and predicted[] holds only
// predicted[0] then. Never throws; no allocation once each QP size (number of stance feet over the horizon) has been
// met once.
#include <array>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "common/config/yaml_config.hpp"
#include "common/mpc/planner_interface.hpp"
#include "common/mpc/srbm.hpp"
#include "common/qp/problem.hpp"
#include "common/qp/solver.hpp"

namespace tvmpc::mpc {

inline constexpr int kConvexStateSize = 12;
using ConvexState = Eigen::Matrix<double, kConvexStateSize, 1>;

struct ConvexMpcConfig {
  int horizon = 10;     // N, 2..kMaxHorizon (the schedule must have this horizon)
  double dt_s = 0.026;  // MPC step [s] (must match the schedule)
  SrbmParams body;      // lumped mass/inertia (same as the time-varying MPC)
  // Q for (roll, pitch, yaw, x, y, z, ωx, ωy, ωz, vx, vy, vz) (MIT's values).
  ConvexState state_weights = (ConvexState() << 0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1).finished();
  double force_weight = 4e-5;  // α [1/N²]
  int qp_max_iterations = 500;
  // Reference feedback (see the header comment; MIT's position clamp is 0.1 m). 0 disables each; on by default.
  double max_position_error_m = 0.1;
  double max_yaw_error_rad = 0.2;
  double tilt_integral_gain_per_s = 1.0;  // [1/s]
  double max_tilt_compensation_rad = 0.25;
};

// Throws std::invalid_argument naming the field.
void ValidateConvexMpcConfig(const ConvexMpcConfig& config);
// Reads a `convex_mpc` mapping: state_weights (12), force_weight, qp_max_iterations, max_position_error_m,
// max_yaw_error_rad, tilt_integral_gain_per_s, max_tilt_compensation_rad (all optional, each >= 0 except the first
// three as before). horizon, dt_s
// and the body come from the caller (shared with the planner config). Calls Finish(); throws config::ConfigError.
ConvexMpcConfig LoadConvexMpcConfig(const config::Node& node, int horizon, double dt_s, const SrbmParams& body);

// 13-state ↔ 12-state conversions (ZYX Euler angles, R = Rz(yaw) Ry(pitch) Rx(roll)).
Eigen::Vector3d EulerZyxFromQuaternion(const Eigen::Quaterniond& q);  // (roll, pitch, yaw), yaw in (−π, π]
Eigen::Quaterniond QuaternionFromEulerZyx(const Eigen::Vector3d& rpy);
ConvexState ToConvexState(const SrbmParams& body, const State& x);
State FromConvexState(const SrbmParams& body, const ConvexState& x);

class ConvexMpc final : public Planner {
 public:
  explicit ConvexMpc(const ConvexMpcConfig& config);  // validates; allocates the solver and scratch
  ~ConvexMpc() override;

  PlannerStatus Update(const PlannerInput& input, PlannerOutput* output) override;
  const char* name() const override { return "convex_mpc"; }

  const ConvexMpcConfig& config() const { return config_; }
  const qp::Problem* last_problem() const { return last_problem_; }  // for --dump-qp and tests
  const qp::Result& last_result() const { return result_; }
  // Reference feedback state of the last update: desired − heuristic start in (x, y), yaw, and the roll/pitch offset.
  Eigen::Vector2d position_offset() const { return position_offset_; }
  double yaw_offset() const { return yaw_offset_; }
  Eigen::Vector2d tilt_compensation() const { return tilt_compensation_; }

 private:
  struct Scratch;
  // Advances the world desired position / yaw and (if integrate_tilt) the tilt integral, or resets them, then
  // shifts scratch_->reference[1..N] by the resulting offsets.
  void UpdateReferenceFeedback(bool restart, bool integrate_tilt, const ConvexState& x0);
  ConvexMpcConfig config_;
  qp::Solver solver_;
  qp::Result result_;
  std::unique_ptr<Scratch> scratch_;
  const qp::Problem* last_problem_ = nullptr;
  // Reference feedback state (reset on restart / first update / failure).
  bool have_reference_state_ = false;
  Eigen::Vector2d desired_position_ = Eigen::Vector2d::Zero();
  double desired_yaw_ = 0;
  Eigen::Vector2d position_offset_ = Eigen::Vector2d::Zero();
  double yaw_offset_ = 0;
  Eigen::Vector2d tilt_compensation_ = Eigen::Vector2d::Zero();
};

}  // namespace tvmpc::mpc
