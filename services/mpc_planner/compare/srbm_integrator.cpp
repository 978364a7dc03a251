#include "services/mpc_planner/compare/srbm_integrator.hpp"

#include <algorithm>

namespace tvmpc::planner::compare {

mpc::State IntegrateSrbm(const mpc::SrbmParams& body, const mpc::State& x, const mpc::Input& forces_world,
                         const mpc::FootPositions& feet, const mpc::ContactFlags& contact, double duration_s,
                         int substeps) {
  const int n = std::max(1, substeps);
  const double h = duration_s / n;
  const auto rate = [&](const mpc::State& s) { return mpc::SrbmDynamics(body, s, forces_world, feet, contact); };
  mpc::State s = x;
  for (int i = 0; i < n; ++i) {
    const mpc::State k1 = rate(s);
    const mpc::State k2 = rate(s + 0.5 * h * k1);
    const mpc::State k3 = rate(s + 0.5 * h * k2);
    const mpc::State k4 = rate(s + h * k3);
    s += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    s.segment<4>(mpc::kQuat).normalize();
  }
  return s;
}

mpc::MeasuredState MeasureSrbm(const mpc::SrbmParams& body, const mpc::State& x) {
  mpc::MeasuredState m;
  m.position_world = x.segment<3>(mpc::kPos);
  m.velocity_world = x.segment<3>(mpc::kVel);
  m.orientation = mpc::VectorToQuat(x.segment<4>(mpc::kQuat)).normalized();
  m.omega_world = mpc::AngularVelocityWorld(body, x);
  return m;
}

}  // namespace tvmpc::planner::compare
