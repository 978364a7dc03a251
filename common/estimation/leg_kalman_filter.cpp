#include "common/estimation/leg_kalman_filter.hpp"

#include <cmath>

namespace tvmpc::estimation {

LegKalmanFilter::LegKalmanFilter(const KalmanParams& params) : params_(params) {
  H_.setZero();
  for (int leg = 0; leg < 4; ++leg) {
    // p_foot - p
    H_.block<3, 3>(3 * leg, 0) = -Eigen::Matrix3d::Identity();
    H_.block<3, 3>(3 * leg, 6 + 3 * leg) = Eigen::Matrix3d::Identity();
    // v
    H_.block<3, 3>(12 + 3 * leg, 3) = Eigen::Matrix3d::Identity();
    // foot height
    H_(24 + leg, 6 + 3 * leg + 2) = 1.0;
  }
  A_.setIdentity();
  Q_.setZero();
  R_.setZero();
}

Eigen::Vector3d LegKalmanFilter::InitialPosition(const Eigen::Vector3d& xy, const Eigen::Matrix3d& R_WB,
                                                 const LegMeasurement& legs) const {
  double sum = 0.0, weight = 0.0;
  for (int leg = 0; leg < 4; ++leg) {
    const double w = legs.trust[leg] > 0.5 ? 1.0 : 0.0;
    sum += w * (R_WB * legs.p_B_foot[leg]).z();
    weight += w;
  }
  const double mean_foot_z = weight > 0 ? sum / weight : 0.0;
  return Eigen::Vector3d(xy.x(), xy.y(),
                         params_.ground_height_m + params_.foot_radius_m - mean_foot_z);
}

void LegKalmanFilter::Initialize(const Eigen::Vector3d& p_W, const Eigen::Matrix3d& R_WB,
                                 const LegMeasurement& legs) {
  x_.setZero();
  x_.segment<3>(0) = p_W;
  for (int leg = 0; leg < 4; ++leg) x_.segment<3>(6 + 3 * leg) = p_W + R_WB * legs.p_B_foot[leg];
  P_.setZero();
  P_.diagonal().segment<3>(0).setConstant(params_.initial_position_variance);
  P_.diagonal().segment<3>(3).setConstant(params_.initial_velocity_variance);
  P_.diagonal().segment<12>(6).setConstant(params_.initial_foot_variance);
  initialized_ = true;
}

bool LegKalmanFilter::Step(double dt, const Eigen::Vector3d& accel_W, const Eigen::Matrix3d& R_WB,
                           const LegMeasurement& legs) {
  if (!(dt > 0.0 && dt <= 0.1) || !initialized_) return false;
  // Predict.
  A_.block<3, 3>(0, 3) = dt * Eigen::Matrix3d::Identity();
  x_.segment<3>(0) += dt * x_.segment<3>(3);
  x_.segment<3>(3) += dt * accel_W;
  Q_.setZero();
  Q_.diagonal().segment<3>(0).setConstant(dt / 20.0 * params_.process_noise_position);
  Q_.diagonal().segment<3>(3).setConstant(9.81 * dt / 20.0 * params_.process_noise_velocity);
  R_.setZero();
  for (int leg = 0; leg < 4; ++leg) {
    const double trust = std::fmin(std::fmax(legs.trust[leg], 0.0), 1.0);
    const double suspect = 1.0 + (1.0 - trust) * params_.high_suspect_number;
    Q_.diagonal().segment<3>(6 + 3 * leg).setConstant(dt * params_.process_noise_foot * suspect);
    R_.diagonal().segment<3>(3 * leg).setConstant(params_.sensor_noise_foot_position * suspect);
    // The velocity rows assume the foot at rest: a leg not believed in contact at all gives no velocity either.
    R_.diagonal().segment<3>(12 + 3 * leg).setConstant(trust > 0.0 ? params_.sensor_noise_foot_velocity * suspect : 1e8);
    // Nor about the ground: with the foot-height row at "suspect" noise, four flying feet would pull the trunk
    // towards the ground through the kinematics.
    R_(24 + leg, 24 + leg) = params_.use_foot_height && trust > 0.0
                                 ? params_.sensor_noise_foot_height * suspect
                                 : 1e8;  // effectively no information
    y_.segment<3>(3 * leg) = R_WB * legs.p_B_foot[leg];
    y_.segment<3>(12 + 3 * leg) = -(R_WB * legs.v_B_foot[leg]);
    y_(24 + leg) = params_.use_foot_height ? params_.ground_height_m + params_.foot_radius_m
                                           : x_(6 + 3 * leg + 2);
  }
  P_ = A_ * P_ * A_.transpose() + Q_;
  // Update.
  innovation_.noalias() = y_ - H_ * x_;
  PHt_.noalias() = P_ * H_.transpose();
  S_.noalias() = H_ * PHt_;
  S_ += R_;
  ldlt_.compute(S_);
  if (ldlt_.info() != Eigen::Success) return false;
  K_.noalias() = ldlt_.solve(PHt_.transpose()).transpose();
  x_.noalias() += K_ * innovation_;
  // Joseph-free covariance update, symmetrized.
  P_.noalias() -= K_ * PHt_.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  return true;
}

}  // namespace tvmpc::estimation
