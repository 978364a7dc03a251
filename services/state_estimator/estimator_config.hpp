#pragma once
// Typed config of the state estimator (configs/state_estimator.yaml; every key in docs/estimation.md).
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "common/estimation/leg_kalman_filter.hpp"
#include "common/estimation/plane_fit.hpp"
#include "common/model/model_config.hpp"

namespace tvmpc::estimator {

struct EstimatorConfig {
  model::RobotModelConfig robot_model;
  double tick_s = 0.002;                 // nominal bridge tick, used when stamps do not advance
  Eigen::Matrix3d R_BI = Eigen::Matrix3d::Identity();  // IMU → trunk, from imu.mount_rpy_rad
  bool remove_initial_yaw = false;
  estimation::KalmanParams kalman;
  double contact_ramp_fraction = 0.2;    // trusted ramp at stance start/end (MIT: 0.2)
  double plan_timeout_s = 0.2;           // plan older than this → all-stance belief
  double stance_trust_threshold = 0.5;   // trust above which a foot feeds the plane fit
  estimation::PlaneFitParams plane_fit;
  double stale_timeout_s = 0.05;         // no low_state this long (wall time) → stale status
};

// Throws config::ConfigError naming the file and key.
EstimatorConfig LoadEstimatorConfig(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace tvmpc::estimator
