#include "common/mpc/srbm_integrator.hpp"

#include <algorithm>

namespace tvmpc::mpc {

State IntegrateSrbm(const SrbmParams& body, const State& x, const Input& forces_world,
                    const FootPositions& feet, const ContactFlags& contact, double duration_s,
                    int substeps) {
  const int n = std::max(1, substeps);
  const double h = duration_s / n;
  const auto rate = [&](const State& s) {
    return SrbmDynamics(body, s, forces_world, feet, contact);
  };
  State s = x;
  for (int i = 0; i < n; ++i) {
    s = Rk4Step(rate, s, h);
    s.segment<4>(kQuat).normalize();
  }
  return s;
}

MeasuredState MeasureSrbm(const SrbmParams& body, const State& x) {
  MeasuredState m;
  m.position_world = x.segment<3>(kPos);
  m.velocity_world = x.segment<3>(kVel);
  m.orientation = VectorToQuat(x.segment<4>(kQuat)).normalized();
  m.omega_world = AngularVelocityWorld(body, x);
  return m;
}

}  // namespace tvmpc::mpc
