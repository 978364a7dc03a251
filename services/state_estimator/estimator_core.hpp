#pragma once
// The state estimator's core: one BodyEstimate per low_state sample.
//
// Inputs: joint angles/rates, the IMU sample, the bridge stamp, and (optionally) the planner's gait
// timing with the tick it is valid at. With no plan, or a plan older than plan_timeout_s, all four
// legs are believed in stance (standing). Output: trunk position/velocity (Kalman filter, W),
// orientation and angular velocity (IMU), feet positions/velocities in W, contact trust, terrain
// plane estimate, status.
// Status: kInitializing on the first sample (filter started from kinematics, assuming the stance
// feet on the ground height), kOk after, kRejectedNan for a sample with a non-finite value (the
// previous estimate is repeated with the new tick, and counted). Step never allocates or throws.
#include <array>
#include <cstdint>

#include <Eigen/Dense>

#include "common/estimation/contact_belief.hpp"
#include "common/estimation/leg_kalman_filter.hpp"
#include "common/estimation/orientation_estimator.hpp"
#include "common/estimation/plane_fit.hpp"
#include "common/model/robot_model.hpp"
#include "services/state_estimator/estimator_config.hpp"

namespace tvmpc::estimator {

enum class EstimateStatus : uint8_t { kOk = 0, kStaleInput, kInitializing, kRejectedNan };

struct EstimatorInputs {
  uint64_t tick = 0;
  uint64_t stamp_ns = 0;
  std::array<double, 12> q{};   // FR, FL, HR, HL × (ab/ad, hip, knee) [rad]
  std::array<double, 12> dq{};  // [rad/s]
  estimation::ImuSample imu;
  bool has_plan_timing = false;
  uint64_t plan_tick = 0;  // tick the timing is valid at
  estimation::GaitTiming plan_timing;
};

struct BodyEstimate {
  uint64_t tick = 0;
  uint64_t stamp_ns = 0;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 4> foot_position_W{};  // foot point (sphere centre)
  std::array<Eigen::Vector3d, 4> foot_velocity_W{};
  std::array<double, 4> contact{};
  estimation::Plane terrain;  // through the contact points (sphere centre − radius·normal)
  EstimateStatus status = EstimateStatus::kInitializing;
};

struct EstimatorCounters {
  int64_t samples = 0;
  int64_t rejected_nan = 0;
  int64_t filter_failures = 0;  // steps whose dt or innovation covariance was unusable
};

class EstimatorCore {
 public:
  // `model` must outlive the core.
  EstimatorCore(const model::RobotModel& model, const EstimatorConfig& config);

  void Step(const EstimatorInputs& in, BodyEstimate* out);
  // The last estimate re-flagged as stale (same tick: nothing new is claimed).
  void MarkStale(BodyEstimate* out) const;
  const EstimatorCounters& counters() const { return counters_; }
  const BodyEstimate& last() const { return last_; }

 private:
  bool Finite(const EstimatorInputs& in) const;

  const model::RobotModel& model_;
  EstimatorConfig config_;
  estimation::OrientationEstimator orientation_;
  estimation::LegKalmanFilter filter_;
  estimation::PlaneFit plane_fit_;
  estimation::LegMeasurement legs_;
  std::array<Eigen::Vector3d, 4> v_B_centre_{};  // sphere-centre velocities relative to the trunk, B
  BodyEstimate last_;
  bool started_ = false;
  uint64_t last_stamp_ns_ = 0;
  EstimatorCounters counters_;
};

}  // namespace tvmpc::estimator
