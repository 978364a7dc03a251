#include "services/commander/timeline.hpp"

#include <algorithm>

namespace tvmpc::commander {

bool HighCommand::SameAs(const HighCommand& o) const {
  return mode == o.mode && gait == o.gait && velocity_body_m_s == o.velocity_body_m_s &&
         yaw_rate_rad_s == o.yaw_rate_rad_s && body_height_m == o.body_height_m && roll_rad == o.roll_rad &&
         pitch_rad == o.pitch_rad && terrain_mode == o.terrain_mode && leap_trigger == o.leap_trigger &&
         leap.position_W == o.leap.position_W && leap.orientation.coeffs() == o.leap.orientation.coeffs() &&
         leap.t_liftoff_s == o.leap.t_liftoff_s && leap.t_land_s == o.leap.t_land_s;
}

int PhaseAt(const Scenario& scenario, double t_s) {
  if (t_s < 0 || scenario.phases.empty()) return -1;
  double start = 0;
  for (size_t i = 0; i < scenario.phases.size(); ++i) {
    start += scenario.phases[i].duration_s;
    if (t_s < start) return static_cast<int>(i);
  }
  return static_cast<int>(scenario.phases.size()) - 1;
}

double PhaseStart(const Scenario& scenario, int index) {
  double start = 0;
  for (int i = 0; i < index && i < static_cast<int>(scenario.phases.size()); ++i) {
    start += scenario.phases[static_cast<size_t>(i)].duration_s;
  }
  return start;
}

HighCommand CommandAt(const Scenario& scenario, double t_s) {
  HighCommand c;
  const int index = PhaseAt(scenario, std::max(t_s, 0.0));
  if (index < 0) return c;
  const Phase& p = scenario.phases[static_cast<size_t>(index)];
  c.mode = p.mode;
  c.gait = p.gait;
  c.body_height_m = p.body_height_m;
  c.roll_rad = p.roll_rad;
  c.pitch_rad = p.pitch_rad;
  c.terrain_mode = p.terrain_mode;
  c.velocity_body_m_s = p.velocity_body_m_s;
  c.yaw_rate_rad_s = p.yaw_rate_rad_s;
  if (p.ramp_s > 0 && index > 0) {
    const Phase& prev = scenario.phases[static_cast<size_t>(index) - 1];
    const double s = std::clamp((t_s - PhaseStart(scenario, index)) / p.ramp_s, 0.0, 1.0);
    c.velocity_body_m_s = prev.velocity_body_m_s + s * (p.velocity_body_m_s - prev.velocity_body_m_s);
    c.yaw_rate_rad_s = prev.yaw_rate_rad_s + s * (p.yaw_rate_rad_s - prev.yaw_rate_rad_s);
    c.roll_rad = prev.roll_rad + s * (p.roll_rad - prev.roll_rad);
    c.pitch_rad = prev.pitch_rad + s * (p.pitch_rad - prev.pitch_rad);
  }
  if (p.leap) {
    c.leap_trigger = true;
    c.leap = *p.leap;
  }
  return c;
}

CommandedMotion CommandedAt(const Scenario& scenario, double t_s) {
  const HighCommand c = CommandAt(scenario, t_s);
  CommandedMotion m;
  m.mode = c.mode;
  m.velocity_body_m_s = c.velocity_body_m_s;
  m.yaw_rate_rad_s = c.yaw_rate_rad_s;
  m.roll_rad = c.roll_rad;
  m.pitch_rad = c.pitch_rad;
  m.terrain_mode = c.terrain_mode;
  const int index = PhaseAt(scenario, t_s);
  m.measure = index >= 0 && t_s < scenario.total_duration_s() && scenario.phases[static_cast<size_t>(index)].measure;
  return m;
}

}  // namespace tvmpc::commander
