#pragma once
// Trunk orientation and angular velocity from the IMU (MIT's estimator takes the IMU's own
// quaternion as the orientation). The IMU is mounted with a fixed rotation R_BI (IMU frame → trunk
// frame B; identity for the simulator). Optionally the yaw of the first sample is removed so the
// robot starts facing world +x. Allocation-free, never throws.
#include <Eigen/Dense>

namespace tvmpc::estimation {

struct ImuSample {
  Eigen::Quaterniond q_WI = Eigen::Quaterniond::Identity();  // IMU frame → world
  Eigen::Vector3d gyro_I = Eigen::Vector3d::Zero();            // [rad/s] in IMU frame
  Eigen::Vector3d accel_I = Eigen::Vector3d::Zero();           // specific force [m/s²], IMU frame
};

struct OrientationEstimate {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_W = Eigen::Vector3d::Zero();  // trunk acceleration in W (gravity removed)
};

class OrientationEstimator {
 public:
  OrientationEstimator(const Eigen::Matrix3d& R_BI, bool remove_initial_yaw, double gravity_m_s2);
  // Restart: the next sample defines the initial yaw again.
  void Reset() { initialized_ = false; }
  OrientationEstimate Update(const ImuSample& sample);
  double initial_yaw() const { return initial_yaw_; }

 private:
  Eigen::Quaterniond q_IB_;  // trunk frame → IMU frame
  Eigen::Matrix3d R_BI_;
  bool remove_initial_yaw_;
  double gravity_;
  bool initialized_ = false;
  double initial_yaw_ = 0.0;
  Eigen::Quaterniond yaw_correction_ = Eigen::Quaterniond::Identity();
};

// Yaw of a rotation (ZYX convention), [rad].
double YawOf(const Eigen::Matrix3d& R);

}  // namespace tvmpc::estimation
