#pragma once
// Typed configuration of the WBC service (configs/wbc.yaml; every key documented in docs/wbc.md).
// Units are in the key names. Setup-time only: LoadWbcConfig throws config::ConfigError naming
// the file and key.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/model/model_config.hpp"
#include "common/wbc/wbc_types.hpp"

namespace tvmpc::wbc_service {

struct JointInterpolationConfig {
  double duration_s = 1.5;                          // time to reach the target pose
  Eigen::Vector3d kp_nm_rad{80.0, 80.0, 80.0};      // ab/ad, hip, knee
  Eigen::Vector3d kd_nm_s_rad{2.0, 2.0, 2.0};
  // Stand up only: each hip target is turned by the trunk's measured pitch, so that the legs end along gravity and
  // the support polygon is under the CoM on a slope (on level ground pitch ~ 0: the configured pose).
  bool legs_along_gravity = true;
};

struct PlannerLinkConfig {
  bool expected = false;          // a planner runs in this composition (lockstep waits for plans)
  int mpc_period_ticks = 13;      // a plan is due on ticks k with k % mpc_period_ticks == 0
  double wait_timeout_s = 1.0;    // lockstep: wall time to wait for the plan of a due tick
  double grace_s = 0.1;           // a late plan is followed (shifted) this long past its due time
};

struct SafetyConfig {
  double body_state_timeout_s = 0.05;    // BodyState_ older than this (ticks x tick_s) -> damping
  double max_tilt_rad = 0.5;             // roll/pitch beyond this in balance/locomotion -> damping
  double joint_limit_margin_rad = 0.1;   // outside URDF limits by more -> damping
  Eigen::Vector3d torque_limit_nm{17.0, 17.0, 26.0};  // feed-forward clamp, ab/ad, hip, knee
  double kp_max_nm_rad = 500.0;          // gains clamped to these
  double kd_max_nm_s_rad = 50.0;
  double damping_kd_nm_s_rad = 1.0;      // damping mode
  double max_foot_force_n = 350.0;       // feed-forward force clamp per axis (MIT)
};

// Leap flight (mode leap, no leg in stance in the plan): the legs follow a joint-space path instead of the world-frame
// swing tasks. They hold their lift-off joints for hold_fraction of the flight, then move on a minimum-jerk profile to
// the landing joints (inverse kinematics of the plan's landing footholds seen from a trunk at the plan's last predicted
// position turned as measured at the end of the hold, or with predict_attitude as predicted for touchdown from the
// trunk rate and the move's own reaction; legs leg_extension_m longer along the trunk's -z), reached settle_s before
// the planned touchdown. PD only (no feed-forward:
// in free fall gravity acts on every link alike). Disabled by default (the world-frame swing tasks, as in locomotion).
struct LeapFlightConfig {
  bool joint_space = false;
  double hold_fraction = 0.3;                     // 0..1 of the flight spent in the lift-off joints
  double settle_s = 0.03;                         // the landing joints are reached this long before touchdown
  double leg_extension_m = 0.0;                   // landing feet this much further along the trunk's -z
  bool predict_attitude = false;                  // aim for the touchdown attitude: current rate + the move's reaction
  Eigen::Vector3d kp_nm_rad{30.0, 30.0, 30.0};    // ab/ad, hip, knee
  Eigen::Vector3d kd_nm_s_rad{1.0, 1.0, 1.0};
};

struct WbcConfig {
  model::RobotModelConfig robot_model;
  double rate_hz = 500.0;                // control rate = low_state rate (500 default, 1000 option)
  wbc::WbcSettings wbc;
  Eigen::Vector3d joint_kp_nm_rad{3.0, 3.0, 3.0};  // joint PD under the WBC (MIT)
  Eigen::Vector3d joint_kd_nm_s_rad{1.0, 0.2, 0.2};
  Eigen::Vector3d stand_q_rad{0.0, -0.8, 1.6};
  Eigen::Vector3d folded_q_rad{0.0, -1.4, 2.7};
  JointInterpolationConfig stand_up;
  JointInterpolationConfig lie_down;
  double balance_weight_floating_base = 1000.0;  // WBIC base weight in balance stand
  double default_body_height_m = 0.30;   // trunk origin above the ground when HighCmd_ gives <= 0
  double mu = 0.4;                       // Coulomb μ when no plan gives the feet's planes (else the plan's)
  double target_rate_m_s = 0.2;          // trunk target height/position slew rate
  double target_rate_rad_s = 0.5;        // trunk target roll/pitch/yaw slew rate
  double swing_height_m = 0.06;          // swing apex along the plane normal
  PlannerLinkConfig planner;
  SafetyConfig safety;
  LeapFlightConfig leap_flight;          // optional section `leap_flight` (docs/wbc.md)
};

WbcConfig LoadWbcConfig(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace tvmpc::wbc_service
