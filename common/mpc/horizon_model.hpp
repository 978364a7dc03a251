#pragma once
// The linear time-varying model of one MPC horizon, shared by both ways of posing the TV-MPC's QP
// (condensed_qp: forces only, dense; stage_qp_solver: states and forces, stage-wise): each step
// linearized on its reference x_lin[k] with that step's footholds (eq. 20–22) and discretized with
// a zero-order hold (eq. 23), with the input restricted to the legs in contact at that step, and
// the stance feet's friction rows (eq. 15–16). Free functions over preallocated storage; no
// allocation, no throw.
#include <array>

#include <Eigen/Dense>

#include "common/math/friction_pyramid.hpp"
#include "common/mpc/planner_interface.hpp"
#include "common/mpc/srbm.hpp"

namespace tvmpc::mpc {

// Rows per stance foot in the condensed QP: the pyramid's faces (a_i · f ≤ 0), then 0 ≤ n · f ≤
// f_z,max on the plane-frame normal force.
inline constexpr int kRowsPerFoot = math::kFrictionFaces + 1;

using BdReduced = Eigen::Matrix<double, kStateSize, Eigen::Dynamic, 0, kStateSize, kInputSize>;

struct HorizonModel {
  int horizon = 0;
  std::array<DiscreteModel, kMaxHorizon> discrete;  // x[k+1] = Ad x[k] + Bd u[k] + cd (12 forces)
  std::array<BdReduced, kMaxHorizon> bd;            // Bd_k restricted to the stance legs' columns
  std::array<int, kMaxHorizon + 1> var_offset{};    // first force variable of step k; [N] = total
  std::array<int, kMaxHorizon + 1> row_offset{};    // first friction row of step k; [N] = total
};

// Number of force variables and friction rows (kRowsPerFoot per stance foot) of a schedule.
void HorizonSize(const HorizonSchedule& schedule, int* num_variables, int* num_rows);

// Fills `model` for `schedule` linearized at x_lin[0..N−1]. False on a bad horizon, dt ≤ 0 or
// non-finite x_lin.
bool DiscretizeHorizon(const SrbmParams& params, const HorizonSchedule& schedule,
                       const State* x_lin, HorizonModel* model);

// The constraint rows of one stance foot on a plane with rotation R_pl, Coulomb coefficient μ and
// normal-force limit f_z,max: rows.row(i) · f ≤ 0 for the kFrictionFaces faces, and
// 0 ≤ rows.row(kFrictionFaces) · f ≤ f_z,max. False when μ or f_z,max is not positive.
bool FootConstraintRows(const Eigen::Matrix3d& plane_rotation, double mu, double fz_max_n,
                        Eigen::Matrix<double, kRowsPerFoot, 3>* rows);

// x[1..N] from x0 and the stance forces `u` (size model.var_offset[N], condensed order: step by
// step, stance legs in leg order); writes the full 12-force inputs (zeros for swing legs) and
// states[0] = x0.
void RolloutHorizon(const HorizonSchedule& schedule, const HorizonModel& model, const State& x0,
                    const Eigen::Ref<const Eigen::VectorXd>& u, Input* forces, State* states);

// The warm-start guess of eq. (19) for the stage-wise solver: the previous plan's forces (full
// 12-force layout, steps 0..N−1) shifted by one step, written in `schedule`'s condensed layout
// into guess[0..HorizonSize); a foot with no previous force one step on (swing then, or the last
// step) gets NaN, which the solver reads as "no guess". `guess` must hold that many entries.
void ShiftedForceGuess(const HorizonSchedule& schedule, const Input* previous_forces,
                       Eigen::Ref<Eigen::VectorXd> guess);

}  // namespace tvmpc::mpc
