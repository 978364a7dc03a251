#pragma once
// The paper's motions as offline closed-loop scenarios (docs/results.md): known terrain, the commanded motion as a
// function of time, the initial state, and the bounds that decide success. Plain data plus the five definitions;
// the runner is closed_loop.hpp.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "common/gait/gait_pattern.hpp"
#include "common/gait/terrain_plane.hpp"
#include "common/mpc/heuristics.hpp"

namespace tvmpc::planner::compare {

// Known terrain: planes, each valid on an x interval; the surface at (x, y) is the highest valid plane there
// (a valley is two planes over all x, a platform is a plane valid from its edge on).
class KnownTerrain {
 public:
  // Throws std::invalid_argument when x_min_m ≥ x_max_m or the normal is not unit-length and upward.
  void Add(const gait::TerrainPlane& plane, double x_min_m = -1e9, double x_max_m = 1e9);
  // The plane under (x, y) (the first plane if none is valid there). Requires at least one plane.
  const gait::TerrainPlane& PlaneAt(double x, double y) const;
  double HeightAt(double x, double y) const;
  bool empty() const { return surfaces_.empty(); }

 private:
  struct Surface {
    gait::TerrainPlane plane;
    double x_min_m;
    double x_max_m;
  };
  std::vector<Surface> surfaces_;
};

enum class MotionKind {
  kWalk,        // the walking heuristic (eq. 30/31) with the commanded velocity, yaw rate and roll
  kOscillate,   // stand, the body rolled back and forth: roll(t) = amplitude sin(2π f t)
  kLeap,        // stand, then the leap heuristic (eq. 33–38) from the trigger, iteration restarted there
  kHold,        // stand holding a fixed pose (the roll = 90° balance)
};

struct LeapSpec {
  double trigger_s = 0.26;
  double lift_off_after_s = 0.156;  // t_LO from the trigger
  double land_after_s = 0.52;       // t_la from the trigger
  double landing_stance_s = 0.52;
  Eigen::Vector3d target_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond target_orientation = Eigen::Quaterniond::Identity();
};

// Success bounds (all must hold): no fall, pyramids never left, goal reached.
struct SuccessBounds {
  double min_height_m = 0.12;         // CoM height above the surface under it
  double max_height_m = 0.65;
  double max_orientation_error_rad = 0.6;  // at any step, against the reference
  double max_pyramid_violation_n = 1e-4;   // applied forces against the plane-frame pyramids
  // Goal, judged on the last `goal_window_s` of the run (a whole gait cycle, so trot ripple averages out).
  double goal_window_s = 0.52;
  double max_final_position_error_m = 0.03;
  double max_final_orientation_error_rad = 0.05;
  double max_mean_velocity_error_m_s = 0.06;  // walking only
  double max_mean_yaw_rate_error_rad_s = 0.3; // walking only
};

struct Scenario {
  std::string name;
  std::string description;
  MotionKind motion = MotionKind::kWalk;
  KnownTerrain terrain;
  int horizon = 10;
  double duration_s = 4.16;
  double settle_s = 1.04;  // errors are measured on [settle_s, duration_s]
  gait::GaitType gait = gait::GaitType::kTrot;
  mpc::BodyAlignment alignment = mpc::BodyAlignment::kLevel;
  double body_height_m = 0.29;  // above the ground plane of the heuristic, along its normal
  // Walking command. velocity_heading is in the heading frame (x forward) when velocity_follows_heading, else in
  // the world; either way it is projected onto the ground plane keeping its speed.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool velocity_follows_heading = true;
  double yaw_rate_rad_s = 0;
  std::function<double(double)> roll_rad = [](double) { return 0.0; };  // commanded body roll at time t
  double roll_amplitude_rad = 0;  // kOscillate
  double roll_frequency_hz = 0;   // kOscillate
  LeapSpec leap;                  // kLeap
  Eigen::Vector3d hold_position = Eigen::Vector3d(0, 0, 0.29);               // kHold target
  Eigen::Quaterniond hold_orientation = Eigen::Quaterniond::Identity();      // kHold target
  // Initial state (at rest unless set) and feet (default: under the hips on the terrain).
  Eigen::Vector3d start_position = Eigen::Vector3d(0, 0, 0.29);
  Eigen::Quaterniond start_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d start_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_omega_world = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> start_feet;  // 4 points, or empty
  SuccessBounds bounds;
};

// The paper's motions (the task list in docs/results.md): slope 25° up / across / down (μ 0.6, body aligned),
// V valley 35° (μ 0.5, body level), leap onto a 0.2 m higher platform tilted 20°, trot turning at 3 rad/s, fast
// roll oscillation in stance, walking with commanded roll ±30°, and the roll = 90° balance.
std::vector<Scenario> PaperScenarios();

}  // namespace tvmpc::planner::compare
