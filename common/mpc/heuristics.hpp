#pragma once
// Reference heuristics x*_H of the paper (eq. 30–38): they fill PlannerInput::heuristic[0..N] (step
// n at time t = n·dt from now). They are first guesses and tails for the iteration (eq. 19), not
// dynamically feasible plans. Pure functions; no allocation, no throw (degenerate inputs are
// documented per function).
#include <array>

#include <Eigen/Dense>

#include "common/mpc/planner_interface.hpp"
#include "common/mpc/srbm.hpp"

namespace tvmpc::mpc {

using Trajectory = std::array<State, kMaxHorizon + 1>;

// A terrain plane: a point on it and R_pl (columns: tangent x, tangent y, normal; world frame;
// paper eq. 16).
struct TerrainPlane {
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d normal() const { return rotation.col(2); }
  // Height of the plane above (x, y) (normal must not be horizontal).
  double HeightAt(double x, double y) const;
  // Plane through `point` with `normal`; its rotation is math::PlaneRotation(normal) (tangent x = the world x axis
  // projected on the plane, or world y when x is nearly normal to it), the frame the planner and the WBC share.
  static TerrainPlane FromNormal(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  // Plane through (0, 0, height) rotated by roll about world x then pitch about world y (R =
  // Ry(pitch) Rx(roll)); with pitch > 0 the plane descends towards +x (z = h − x tan pitch), like a
  // body pitched nose-down.
  static TerrainPlane Tilted(double height_m, double roll_rad, double pitch_rad);
};

// V-shaped terrain (eq. 32): the surface is the higher of two planes at each (x, y) (a valley).
struct VTerrain {
  std::array<TerrainPlane, 2> sides;
  const TerrainPlane& PlaneAt(double x, double y) const;
  double HeightAt(double x, double y) const;
};

enum class BodyAlignment : std::uint8_t {
  kLevel,  // eq. (30): commanded roll/pitch relative to the world horizontal (also the V-terrain
           // rule, eq. 32)
  kPlane,  // eq. (31): commanded roll/pitch relative to the terrain plane (body parallel to the
           // plane)
};

struct LocomotionCommand {
  Eigen::Vector3d velocity_world =
      Eigen::Vector3d::Zero();  // v_cmd; its component along the plane normal is dropped
  double yaw_rate_rad_s = 0.0;  // about the world z (kLevel) or the plane normal (kPlane)
  double body_height_m = 0.29;  // CoM distance from the plane along its normal
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  // Add I(q(t)) ω_cmd of the commanded yaw rate to L2 (the paper's heuristic keeps L about the CoM
  // at 0; with the spin term the heuristic is consistent with its own orientation rate).
  bool include_spin_momentum = true;
};

// Yaw (heading) of an orientation: atan2(R10, R00) of the ZYX decomposition.
double HeadingYaw(const Eigen::Quaterniond& q);
// Orientation of yaw ψ with the body z axis along `normal` (exact ZYX yaw ψ: R = Rz(ψ) Ry(θ')
// Rx(φ')), then the commanded roll/pitch on top: R · Ry(pitch) Rx(roll). With normal = world z this
// is E2RM(roll, pitch, ψ) (eq. 30); otherwise it is eq. (31): on a plane pitched by θ about y with
// ψ = 0 the body pitch is θ.
Eigen::Quaterniond PlaneAlignedOrientation(const Eigen::Vector3d& normal, double yaw_rad,
                                           double roll_rad, double pitch_rad);

// Walking heuristic (eq. 30/31): r(t) = r0 + t v, ṙ = v, L2 = m r × v (+ spin term), q(t) from yaw
// ψ0 + t ψ̇. r0 = the measured position moved along the plane normal to body_height_m; ψ0 = the
// measured heading.
void WalkingHeuristic(const SrbmParams& params, const MeasuredState& now,
                      const LocomotionCommand& command, const TerrainPlane& ground,
                      BodyAlignment alignment, int horizon, double dt_s, Trajectory* out);

// Constant pose (stand, balance): r, q held, ṙ = 0, L2 = 0.
void HoldPoseHeuristic(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                       int horizon, Trajectory* out);

// Leap (eq. 33–38). Times are seconds since the trigger (when the iteration is restarted).
struct LeapPlan {
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero();                // r0
  Eigen::Quaterniond start_orientation = Eigen::Quaterniond::Identity();   // q_r0
  Eigen::Vector3d target_position = Eigen::Vector3d::Zero();               // r_f
  Eigen::Quaterniond target_orientation = Eigen::Quaterniond::Identity();  // q_rf
  double lift_off_s = 0.2;                                                 // t_LO
  double landing_s = 0.5;                                                  // t_la > t_LO
};
// Ballistic take-off velocity v_H (eq. 36).
Eigen::Vector3d LeapVelocity(const SrbmParams& params, const LeapPlan& plan);
// Constant angular momentum about the CoM in flight, L_H (eq. 38): M⁺(q_mid)(q_rf − q_r0)/(t_la −
// t_LO), M(q) = Q(q) I(q)⁻¹; q_rf is first put in q_r0's hemisphere.
Eigen::Vector3d LeapAngularMomentum(const SrbmParams& params, const LeapPlan& plan);
// x*_0(t) at t = time_since_trigger_s + n·dt_s for n = 0..horizon: hold (33), flight (34, 37: L2 =
// L_H + m r × ṙ), landing hold (35).
void LeapHeuristic(const SrbmParams& params, const LeapPlan& plan, double time_since_trigger_s,
                   int horizon, double dt_s, Trajectory* out);

}  // namespace tvmpc::mpc
