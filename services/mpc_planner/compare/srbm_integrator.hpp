#pragma once
// The plant of the offline comparison: the nonlinear single-rigid-body model of the paper (eq. 11, as
// mpc::SrbmDynamics evaluates it) integrated with classical fourth-order Runge–Kutta while the ground reaction
// forces and foot positions are held over one MPC step (zero-order hold, as the planner assumes). Both planners
// drive this same plant. Legs are massless: a foot is wherever the plan put it.
//
// State x = [r, ṙ, L2 (about the world origin), q (w x y z, body→world)], world frame, SI units. The quaternion is
// renormalized after every step. Pure functions, no allocation, no throw.
#include "common/mpc/planner_interface.hpp"
#include "common/mpc/srbm.hpp"

namespace tvmpc::planner::compare {

// x(t + duration_s) from x(t) with u, the feet and their contact flags held; `substeps` RK4 steps (≥ 1).
mpc::State IntegrateSrbm(const mpc::SrbmParams& body, const mpc::State& x, const mpc::Input& forces_world,
                         const mpc::FootPositions& feet, const mpc::ContactFlags& contact, double duration_s,
                         int substeps);

// The measured-state view of x the planners read (position, velocity, unit orientation, world ω).
mpc::MeasuredState MeasureSrbm(const mpc::SrbmParams& body, const mpc::State& x);

}  // namespace tvmpc::planner::compare
