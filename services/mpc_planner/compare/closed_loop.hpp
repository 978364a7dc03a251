#pragma once
// Offline closed loop of one scenario with one planner: every MPC step the gait scheduler and footstep heuristic
// of common/gait build the horizon schedule (footholds, per-foot plane rotations and μ from the known terrain), the
// scenario's heuristic fills the reference, the planner (TvMpc or ConvexMpc, configured from the planner service's
// config) solves, and its first forces drive the nonlinear SRBM (common/mpc/srbm_integrator.hpp) for one step. Feet touch down
// where the plan put them (massless legs).
//
// Setup path (not real time): allocates; throws std::invalid_argument on an unusable scenario.
#include <array>
#include <string>
#include <vector>

#include "common/mpc/planner_interface.hpp"
#include "services/mpc_planner/compare/scenario.hpp"
#include "services/mpc_planner/planner_config.hpp"

namespace tvmpc::planner::compare {

struct StepRecord {
  double time_s = 0;
  mpc::State state;                               // before the step
  mpc::Input force;                               // applied over the step
  std::array<bool, mpc::kNumLegs> contact{};      // applied over the step
  mpc::FootPositions feet{};
  mpc::State reference;                           // scenario reference at this time (for the errors)
  std::array<mpc::State, mpc::kMaxHorizon + 1> predicted{};  // the plan made at this step
  double solve_time_us = 0;
  bool solved = false;                            // planner status kOk
};

struct ScenarioMetrics {
  bool success = false;
  bool fell = false;
  bool goal_reached = false;
  std::string failure_reason;          // empty on success
  int planner_failures = 0;            // updates not kOk (zero forces applied then)
  double rms_position_error_m = 0;     // over [settle, end]
  double rms_velocity_error_m_s = 0;
  double rms_orientation_error_rad = 0;
  double max_orientation_error_rad = 0;
  double min_pyramid_margin_n = 0;     // min over steps and stance feet of min(μ f_n − |f_t|, f_n); < 0 = violated
  double max_pyramid_violation_n = 0;
  double final_position_error_m = 0;   // mean over the goal window
  double final_orientation_error_rad = 0;
  double mean_velocity_error_m_s = 0;  // walking: |mean velocity − command| over the goal window
  double mean_yaw_rate_error_rad_s = 0;
  double solve_median_us = 0;
  double solve_p90_us = 0;
};

struct ScenarioRun {
  std::string scenario;
  std::string planner;
  int horizon = 0;
  double dt_s = 0;
  int trigger_step = -1;   // leap: the step at which the iteration restarted
  int lift_off_step = -1;  // leap: the first step without contact
  std::vector<StepRecord> steps;
  mpc::State final_state;
  ScenarioMetrics metrics;
};

// Runs `scenario` with `choice`; `base` supplies weights, dt, body, footstep parameters and f_z,max (the horizon is
// the scenario's, for both planners). Substeps: RK4 steps per MPC step. plant_scale multiplies the mass and
// inertia of the simulated body (not the planners' model): 1 = the planners' model is exact.
ScenarioRun RunScenario(const Scenario& scenario, const PlannerConfig& base, PlannerChoice choice,
                        int substeps = 8, double plant_scale = 1.0);

// Angle of the rotation between two orientations [rad], sign-insensitive.
double OrientationError(const Eigen::Vector4d& q_a, const Eigen::Vector4d& q_b);

}  // namespace tvmpc::planner::compare
