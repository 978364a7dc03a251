#include "common/estimation/orientation_estimator.hpp"

#include <cmath>

namespace tvmpc::estimation {

double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

OrientationEstimator::OrientationEstimator(const Eigen::Matrix3d& R_BI, bool remove_initial_yaw,
                                           double gravity_m_s2)
    : q_IB_(Eigen::Quaterniond(R_BI).conjugate()),
      R_BI_(R_BI),
      remove_initial_yaw_(remove_initial_yaw),
      gravity_(gravity_m_s2) {}

OrientationEstimate OrientationEstimator::Update(const ImuSample& sample) {
  OrientationEstimate out;
  Eigen::Quaterniond q_WB = (sample.q_WI.normalized() * q_IB_).normalized();
  if (!initialized_) {
    initialized_ = true;
    initial_yaw_ = YawOf(q_WB.toRotationMatrix());
    yaw_correction_ = remove_initial_yaw_
                          ? Eigen::Quaterniond(Eigen::AngleAxisd(-initial_yaw_, Eigen::Vector3d::UnitZ()))
                          : Eigen::Quaterniond::Identity();
  }
  q_WB = yaw_correction_ * q_WB;
  if (q_WB.w() < 0) q_WB.coeffs() = -q_WB.coeffs();  // canonical hemisphere for consumers
  out.q_WB = q_WB;
  out.R_WB = q_WB.toRotationMatrix();
  out.omega_B = R_BI_ * sample.gyro_I;
  out.omega_W = out.R_WB * out.omega_B;
  out.accel_W = out.R_WB * (R_BI_ * sample.accel_I) - Eigen::Vector3d(0.0, 0.0, gravity_);
  return out;
}

}  // namespace tvmpc::estimation
