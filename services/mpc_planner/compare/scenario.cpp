#include "services/mpc_planner/compare/scenario.hpp"

#include <algorithm>
#include <cmath>

namespace tvmpc::planner::compare {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.026;  // the planner config's MPC step; durations below are whole steps

gait::TerrainPlane Plane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal, double mu) {
  gait::TerrainPlane p;
  p.point_world = point;
  p.normal_world = normal.normalized();
  p.mu = mu;
  return p;
}

// Plane through `point` rising at `angle` towards +x (normal = Ry(−angle) e_z).
gait::TerrainPlane RisingTowardsX(const Eigen::Vector3d& point, double angle, double mu) {
  return Plane(point, Eigen::Vector3d(-std::sin(angle), 0, std::cos(angle)), mu);
}

Scenario Slope(const std::string& direction, const Eigen::Vector3d& velocity_world) {
  Scenario s;
  const double slope = 25 * kDeg;
  const gait::TerrainPlane plane = RisingTowardsX(Eigen::Vector3d::Zero(), slope, 0.6);
  s.name = "slope25_" + direction;
  s.description = "trot " + direction + " a 25 deg slope (mu 0.6) at 0.3 m/s, body aligned to the plane (eq. 31)";
  s.terrain.Add(plane);
  s.alignment = mpc::BodyAlignment::kPlane;
  s.velocity = velocity_world;
  s.velocity_follows_heading = false;
  s.start_position = plane.point_world + s.body_height_m * plane.normal_world;
  s.start_orientation = mpc::PlaneAlignedOrientation(plane.normal_world, 0, 0, 0);
  return s;
}

}  // namespace

std::vector<Scenario> PaperScenarios() {
  std::vector<Scenario> out;

  // (1) 25° slope, μ 0.6: up, across, down.
  out.push_back(Slope("up", Eigen::Vector3d(0.3, 0, 0)));
  out.push_back(Slope("across", Eigen::Vector3d(0, 0.3, 0)));
  out.push_back(Slope("down", Eigen::Vector3d(-0.3, 0, 0)));

  {  // (2) V valley along x, sides 35°, μ 0.5 < tan 35° = 0.70: no foot can push vertically.
    Scenario s;
    const double side = 35 * kDeg;
    s.name = "v_valley35";
    s.description = "trot along a V valley (sides 35 deg, mu 0.5), body level (eq. 30), per-foot planes (eq. 32)";
    s.terrain.Add(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, -std::sin(side), std::cos(side)), 0.5));
    s.terrain.Add(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, std::sin(side), std::cos(side)), 0.5));
    s.velocity = Eigen::Vector3d(0.3, 0, 0);
    s.body_height_m = 0.29;  // above the valley line
    out.push_back(s);
  }

  {  // (3) Leap onto a platform 0.2 m higher whose top rises 20° towards +x; land aligned with it.
    Scenario s;
    const double tilt = 20 * kDeg;
    const gait::TerrainPlane platform = RisingTowardsX(Eigen::Vector3d(0.5, 0, 0.2), tilt, 0.6);
    s.name = "leap_platform";
    s.description = "leap 0.5 m forward onto a platform 0.2 m higher tilted 20 deg, landing aligned (eq. 33-38)";
    s.motion = MotionKind::kLeap;
    s.terrain.Add(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.6));
    s.terrain.Add(platform, 0.25);
    s.horizon = 24;
    s.leap.trigger_s = 10 * kDt;
    s.leap.lift_off_after_s = 6 * kDt;
    s.leap.land_after_s = 20 * kDt;
    s.leap.landing_stance_s = 20 * kDt;
    s.leap.target_position = platform.point_world + 0.29 * platform.normal_world;
    s.leap.target_orientation = mpc::PlaneAlignedOrientation(platform.normal_world, 0, 0, 0);
    s.duration_s = 60 * kDt;
    s.settle_s = 0;
    out.push_back(s);
  }

  {  // (4a) Trot turning in place at 4 rad/s.
    Scenario s;
    s.name = "turn_4radps";
    s.description = "trot turning in place at 4 rad/s on flat ground (mu 0.6)";
    s.terrain.Add(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.6));
    s.yaw_rate_rad_s = 4.0;
    out.push_back(s);
  }

  {  // (4b) Fast roll oscillation in stance.
    Scenario s;
    s.name = "roll_oscillation";
    s.description = "stand, body roll 20 deg amplitude at 1.5 Hz (peak 3.3 rad/s), flat ground (mu 0.6)";
    s.motion = MotionKind::kOscillate;
    s.gait = gait::GaitType::kStand;
    s.terrain.Add(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.6));
    s.roll_amplitude_rad = 20 * kDeg;
    s.roll_frequency_hz = 1.5;
    s.bounds.max_final_orientation_error_rad = 0.06;
    out.push_back(s);
  }

  {  // (5) Walking with commanded body roll +30°, then −30° (ramped over 0.52 s each time).
    Scenario s;
    s.name = "walk_roll30";
    s.description = "trot at 0.3 m/s on flat ground (mu 0.6) with commanded body roll +30 deg, then -30 deg";
    s.terrain.Add(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.6));
    s.velocity = Eigen::Vector3d(0.3, 0, 0);
    s.duration_s = 200 * kDt;
    s.roll_rad = [](double t) {
      const double a = 30 * kDeg;
      const double ramp = 20 * kDt;
      const double flip = 80 * kDt;
      if (t < flip) return a * std::min(1.0, t / ramp);
      return a * (1.0 - 2.0 * std::min(1.0, (t - flip) / ramp));
    };
    out.push_back(s);
  }

  {  // Singularity case: balance with the body rolled 90° (its side towards the floor: the floor is a wall in body
     // coordinates), from a perturbed start. Roll-pitch-yaw models are at their small-angle limit here.
    Scenario s;
    const Eigen::Quaterniond side(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
    s.name = "balance_roll90";
    s.description = "balance rolled 90 deg (feet on the plane the body's side faces), perturbed start";
    s.motion = MotionKind::kHold;
    s.gait = gait::GaitType::kStand;
    s.terrain.Add(Plane(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.6));
    s.hold_position = Eigen::Vector3d(0, 0, 0.2);
    s.hold_orientation = side;
    s.start_position = Eigen::Vector3d(0.02, 0.01, 0.19);
    s.start_velocity = Eigen::Vector3d(0.1, 0, 0);
    s.start_orientation = side * Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d(0.3, 1, 0.5).normalized()));
    s.start_omega_world = Eigen::Vector3d(0.3, 0, 0.2);
    s.start_feet = {Eigen::Vector3d(0.19, -0.1, 0), Eigen::Vector3d(0.19, 0.1, 0), Eigen::Vector3d(-0.19, -0.1, 0),
                    Eigen::Vector3d(-0.19, 0.1, 0)};
    s.duration_s = 80 * kDt;
    s.bounds.max_final_position_error_m = 0.01;
    s.bounds.max_final_orientation_error_rad = 0.02;
    out.push_back(s);
  }
  return out;
}

}  // namespace tvmpc::planner::compare
