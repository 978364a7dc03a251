#include "common/estimation/orientation_estimator.hpp"

#include <gtest/gtest.h>

namespace tvmpc::estimation {
namespace {

TEST(OrientationEstimator, MountRotationGyroAndGravityRemoval) {
  // IMU mounted upside down about x relative to the trunk.
  const Eigen::Matrix3d R_BI = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  OrientationEstimator est(R_BI, false, 9.81);
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 0.5, 0.8).normalized()));
  ImuSample s;
  s.q_WI = q_WB * Eigen::Quaterniond(R_BI);  // R_WI = R_WB R_BI
  const Eigen::Vector3d omega_B(0.1, -0.2, 0.3);
  s.gyro_I = R_BI.transpose() * omega_B;
  // At rest the accelerometer measures +g upwards, in IMU coordinates.
  s.accel_I = (q_WB.toRotationMatrix() * R_BI).transpose() * Eigen::Vector3d(0, 0, 9.81);
  const OrientationEstimate e = est.Update(s);
  EXPECT_TRUE(e.R_WB.isApprox(q_WB.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(e.omega_B.isApprox(omega_B, 1e-12));
  EXPECT_TRUE(e.omega_W.isApprox(q_WB.toRotationMatrix() * omega_B, 1e-12));
  EXPECT_LT(e.accel_W.norm(), 1e-12);
}

TEST(OrientationEstimator, RemovesInitialYawOnly) {
  OrientationEstimator est(Eigen::Matrix3d::Identity(), true, 9.81);
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond pitch(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  ImuSample s;
  s.q_WI = yaw * pitch;
  OrientationEstimate e = est.Update(s);
  EXPECT_NEAR(est.initial_yaw(), 1.0, 1e-12);
  EXPECT_TRUE(e.R_WB.isApprox(pitch.toRotationMatrix(), 1e-12));
  // A later yaw of 1.5 rad reads as 0.5 rad.
  s.q_WI = Eigen::Quaterniond(Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitZ()));
  e = est.Update(s);
  EXPECT_NEAR(YawOf(e.R_WB), 0.5, 1e-12);
}

}  // namespace
}  // namespace tvmpc::estimation
