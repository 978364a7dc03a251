#pragma once
// SimCore: the simulated Mini Cheetah (Simbody physics, motor drivers, contact with the terrain, sensors),
// driven tick by tick with plain structs and no DDS types, so that tests run it in-process and
// sim_bridge/main.cpp only moves these structs to and from DDS.
//
// Use per tick k (time k * tick_s):  Sense(&low_state) -> SubmitCommand(cmd for tick k) -> Step() -> k+1.
// Commands: a rejected command (NaN/inf, gains outside [0, max], unknown mode, oversized feed-forward) is
// counted and never integrated; the previous accepted command stays active. With no accepted command yet, or
// the last one older than command_timeout_s (sim time), all joints are in damping mode.
// Failure behaviour: construction and Reset throw on bad URDF/config; Step/Sense/SubmitCommand never throw
// (an integrator failure is returned as StepStatus::kIntegratorFailed and the state is left at the last tick).
#include <array>
#include <cstdint>
#include <memory>

#include <Eigen/Dense>

#include "sim_bridge/motor_model.hpp"
#include "sim_bridge/sim_config.hpp"
#include "sim_bridge/terrain.hpp"

namespace tvmpc::sim {

struct LowCmdInput {
  uint64_t tick = 0;  // low_state tick the command answers (informational for the core)
  std::array<JointCommand, kNumJoints> joints{};
};

struct LowStateOutput {
  uint64_t tick = 0;
  double sim_time_s = 0.0;
  std::array<double, kNumJoints> q{}, dq{}, tau_est{};  // rad, rad/s, applied motor torque N*m
  std::array<double, 4> imu_quaternion_wxyz{};          // R_WI
  std::array<double, 3> gyro_rad_s{};                   // omega in the IMU frame
  std::array<double, 3> accel_m_s2{};                   // specific force (a - g) in the IMU frame
  bool damping_mode = false;                            // no valid recent command: motors damped
};

struct GroundTruthOutput {
  uint64_t tick = 0;
  double sim_time_s = 0.0;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();  // trunk origin
  Eigen::Quaterniond quaternion_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();  // trunk origin
  Eigen::Vector3d omega_W = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 4> foot_position_W{};      // foot sphere centres
  std::array<Eigen::Vector3d, 4> foot_force_W{};         // terrain force on each foot
  std::array<bool, 4> foot_contact{};
  Eigen::Vector3d other_contact_force_W = Eigen::Vector3d::Zero();  // knees + trunk
  int other_contacts = 0;                                           // touching non-foot spheres
  double kinetic_energy_j = 0.0;
  double potential_energy_j = 0.0;  // gravity (zero at z = 0) + elastic energy stored in contacts
  Eigen::Matrix<double, kNumJoints, 1> q = Eigen::Matrix<double, kNumJoints, 1>::Zero();
  Eigen::Matrix<double, kNumJoints, 1> dq = Eigen::Matrix<double, kNumJoints, 1>::Zero();
};

struct CommandCounters {
  uint64_t accepted = 0;
  uint64_t rejected_non_finite = 0;
  uint64_t rejected_gain = 0;
  uint64_t rejected_mode = 0;
  uint64_t rejected_feed_forward = 0;
  uint64_t rejected() const {
    return rejected_non_finite + rejected_gain + rejected_mode + rejected_feed_forward;
  }
};

struct IntegratorStats {
  int64_t steps_taken = 0;
  int64_t realizations = 0;           // every evaluation of the equations of motion (Jacobian columns included)
  int64_t error_test_failures = 0;    // rejected internal steps
  int64_t convergence_failures = 0;   // Newton iterations that did not converge
  int64_t iterations = 0;             // Newton iterations
  int64_t failures = 0;               // Step() calls that returned kIntegratorFailed
};

enum class StepStatus : uint8_t { kOk = 0, kIntegratorFailed };

class SimCore {
 public:
  // Builds the Simbody model from config.urdf_file and places the robot per config.initial.
  SimCore(const SimConfig& config, const Terrain& terrain);
  ~SimCore();
  SimCore(const SimCore&) = delete;
  SimCore& operator=(const SimCore&) = delete;

  // Restarts at tick 0: folded or standing pose, trunk lowered onto the terrain (config.initial), zero
  // velocity, no command (damping), contacts unanchored, noise generator reseeded.
  void Reset(InitialPose pose);
  // Restarts at tick 0 in the given pose (trunk position/orientation in W, 12 joint angles). Returns false
  // (and changes nothing) for non-finite values.
  bool ResetToPose(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB,
                   const Eigen::Matrix<double, kNumJoints, 1>& q);

  // Validates and latches a command; returns why it was rejected (kOk = accepted).
  CommandCheck SubmitCommand(const LowCmdInput& cmd);
  // Advances the physics by one tick.
  StepStatus Step();
  StepStatus Step(const LowCmdInput& cmd) {
    SubmitCommand(cmd);
    return Step();
  }

  // Sensor readings at the current tick (noise and bias per config; advances the noise generator).
  void Sense(LowStateOutput* out);
  void GetGroundTruth(GroundTruthOutput* out) const;

  // Constant force on the trunk origin (world frame) for `duration_s` from now. Non-finite input ignored.
  void Push(const Eigen::Vector3d& force_W, double duration_s);

  uint64_t tick() const { return tick_; }
  double time_s() const;
  bool damping_mode() const;
  const CommandCounters& counters() const { return counters_; }
  IntegratorStats integrator_stats() const;
  const SimConfig& config() const { return config_; }
  const Terrain& terrain() const { return terrain_; }
  double total_mass_kg() const;

  struct Impl;  // Simbody objects (sim_core.cpp)

 private:
  SimConfig config_;
  Terrain terrain_;
  std::unique_ptr<Impl> impl_;
  uint64_t tick_ = 0;
  CommandCounters counters_;
};

}  // namespace tvmpc::sim
