#pragma once
// Timeline: the scenario's command as a function of scenario time (seconds since the first
// motion sample), with the velocity/yaw-rate ramps. Pure functions of the scenario; no state.
#include <cstdint>

#include "services/commander/run_metrics.hpp"
#include "services/commander/scenario.hpp"

namespace tvmpc::commander {

// The commander's output: the fields of HighCmd_ as plain data (services/commander/
// commander_messages.hpp translates). sequence increases with every command sent.
struct HighCommand {
  uint64_t sequence = 0;
  Mode mode = Mode::kPassive;
  Gait gait = Gait::kStand;
  Eigen::Vector3d velocity_body_m_s = Eigen::Vector3d::Zero();
  double yaw_rate_rad_s = 0.0;
  double body_height_m = 0.0;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  TerrainMode terrain_mode = TerrainMode::kFlat;
  bool leap_trigger = false;
  LeapTarget leap;

  // Same content (everything but the sequence number).
  bool SameAs(const HighCommand& other) const;
};

// Index of the phase active at time t (the last phase's index once t passes the end; -1 for t < 0).
int PhaseAt(const Scenario& scenario, double t_s);
// Start time of phase i [s].
double PhaseStart(const Scenario& scenario, int index);
// Command (sequence 0) of the timeline at time t; clamps t to the scenario's span.
HighCommand CommandAt(const Scenario& scenario, double t_s);
// What the metrics compare against at time t.
CommandedMotion CommandedAt(const Scenario& scenario, double t_s);

}  // namespace tvmpc::commander
