#pragma once
// The offline plant: the nonlinear single-rigid-body model of the paper (eq. 11, as SrbmDynamics
// evaluates it) integrated with classical fourth-order Runge–Kutta while the ground reaction forces
// and foot positions are held over one MPC step (zero-order hold, as the planner assumes). The one
// integrator of the offline comparison (services/mpc_planner/compare) and the closed-loop tests of
// common/mpc and the planner service. Legs are massless: a foot is wherever the plan put it.
//
// State x = [r, ṙ, L2 (about the world origin), q (w x y z, body→world)], world frame, SI units.
// The quaternion is renormalized after every step. Pure functions, no allocation, no throw.
#include "common/mpc/planner_interface.hpp"
#include "common/mpc/srbm.hpp"

namespace tvmpc::mpc {

// One classical RK4 step of ẋ = rate(x) over h (the building block of IntegrateSrbm; the tests also
// integrate linearized models with it).
template <class Rate>
State Rk4Step(const Rate& rate, const State& x, double h) {
  const State k1 = rate(x);
  const State k2 = rate(x + 0.5 * h * k1);
  const State k3 = rate(x + 0.5 * h * k2);
  const State k4 = rate(x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// x(t + duration_s) from x(t) with u, the feet and their contact flags held; `substeps` RK4 steps
// (≥ 1).
State IntegrateSrbm(const SrbmParams& body, const State& x, const Input& forces_world,
                    const FootPositions& feet, const ContactFlags& contact, double duration_s,
                    int substeps);

// The measured-state view of x the planners read (position, velocity, unit orientation, world ω).
MeasuredState MeasureSrbm(const SrbmParams& body, const State& x);

}  // namespace tvmpc::mpc
