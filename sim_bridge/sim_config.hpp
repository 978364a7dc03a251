#pragma once
// Typed configuration of the simulator bridge (configs/sim_bridge.yaml); every key is documented in
// docs/simulator.md. Units are in the key names. Relative file paths in the YAML are resolved against the
// folder of the YAML file.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "sim_bridge/contact_model.hpp"
#include "sim_bridge/motor_model.hpp"

namespace tvmpc::sim {

enum class TimeMode { kLockstep, kRealtime };
enum class LockstepTimeoutAction { kExit, kDamping };  // what a missing low_cmd in lockstep leads to
// Simbody integrators (docs/simulator.md, "Integrators"): cpodes (implicit BDF, variable step only); the
// explicit Runge-Kutta family and the semi-explicit Euler/Verlet schemes, error-controlled or at fixed_step_s.
enum class IntegratorMethod {
  kCpodes,
  kRungeKuttaMerson,
  kRungeKutta3,
  kRungeKutta2,
  kExplicitEuler,
  kSemiExplicitEuler,   // fixed step only
  kSemiExplicitEuler2,
  kVerlet,
};
enum class InitialPose { kFolded, kStanding };

struct TimeConfig {
  TimeMode mode = TimeMode::kLockstep;
  double tick_s = 0.002;              // physics/sensor tick (0.002 default, 0.001 option)
  double lockstep_timeout_s = 5.0;    // wall time to wait for low_cmd of tick k
  LockstepTimeoutAction on_lockstep_timeout = LockstepTimeoutAction::kExit;
};

struct IntegratorConfig {
  IntegratorMethod method = IntegratorMethod::kCpodes;
  double accuracy = 1e-3;               // relative accuracy of the variable-step integrator
  double fixed_step_s = 0.0;            // > 0: fixed step (a whole number of steps per tick); 0 = error-controlled
  double max_step_s = 0.0;              // 0 = no limit below the tick
  double initial_step_s = 0.0;          // first step after a (re)start; 0 = integrator's choice
  bool restart_on_command = false;      // restart the integrator when the joint command changes
  bool implicit_contact_damping = true; // fixed step: contact damping integrated implicitly (contact_model.hpp)
};

struct ImuConfig {
  Eigen::Vector3d rpy_in_trunk_rad = Eigen::Vector3d::Zero();     // R_BI (trunk B to IMU I)
  Eigen::Vector3d position_in_trunk_m = Eigen::Vector3d::Zero();  // IMU origin in B
  double gyro_noise_std_rad_s = 0.0;
  Eigen::Vector3d gyro_bias_rad_s = Eigen::Vector3d::Zero();
  double accel_noise_std_m_s2 = 0.0;
  Eigen::Vector3d accel_bias_m_s2 = Eigen::Vector3d::Zero();
  double orientation_noise_std_rad = 0.0;  // small random rotation applied to the reported quaternion
};

struct EncoderConfig {
  double q_noise_std_rad = 0.0;
  double dq_noise_std_rad_s = 0.0;
};

struct InitialConfig {
  InitialPose pose = InitialPose::kFolded;
  Eigen::Vector2d position_xy_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  Eigen::Vector3d standing_q_rad{0.0, -0.8, 1.6};  // ab/ad, hip, knee, all legs
  Eigen::Vector3d folded_q_rad{0.0, -1.4, 2.7};
  double clearance_m = 0.0;  // gap between the lowest contact sphere and the terrain at reset
  bool align_to_terrain = true;  // tilt the trunk to the terrain normal under it (keeps the yaw)
};

struct GeometryConfig {
  double knee_radius_m = 0.02;        // contact sphere at every knee joint
  double box_corner_radius_m = 0.01;  // URDF box collisions become 8 corner spheres of this radius
};

// Motor rotors as bodies spinning at gear_ratio x joint rate (a gear constraint), so the reflected inertia
// gr^2 I_spin (2.3e-3 / 2.3e-3 / 5.5e-3 kg m^2, far above the shank's own inertia) is in the dynamics.
// Rotor masses are already lumped into the URDF links; each rotor body adds only 1 g.
struct RotorConfig {
  bool enabled = false;
  Eigen::Vector3d gear_ratio{6.0, 6.0, 9.33};  // ab/ad, hip, knee
  double spin_inertia_kg_m2 = 63e-6;
  double transverse_inertia_kg_m2 = 33e-6;
};

struct SimConfig {
  std::string urdf_file;     // absolute after loading
  std::string terrain_file;  // absolute after loading
  double gravity_m_s2 = 9.81;
  TimeConfig time;
  IntegratorConfig integrator;
  MotorParams motor;                 // viscous/coulomb come from the URDF <dynamics> of each joint
  RotorConfig rotors;
  double command_timeout_s = 0.1;    // older accepted command -> damping mode
  double command_blend_s = 0.0;      // drivers move linearly to a new command over this time (0 = step)
  ContactParams contact;
  GeometryConfig geometry;
  ImuConfig imu;
  EncoderConfig encoders;
  uint64_t noise_seed = 1;
  InitialConfig initial;
};

// Loads configs/sim_bridge.yaml-style files; throws config::ConfigError naming the file and key.
SimConfig LoadSimConfig(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace tvmpc::sim
