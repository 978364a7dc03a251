#pragma once
// MIT's linear Kalman filter for the trunk position and velocity (world frame W), fusing the
// accelerometer (as the process input) with leg kinematics of the feet believed in stance.
//
// State x (18) = [p (3), v (3), p_foot_0..3 (12)], all in W; p is the trunk origin, p_foot the
// centre of each foot's contact sphere (the model's foot point).
// Process:     p⁺ = p + v dt,  v⁺ = v + a_W dt,  p_foot⁺ = p_foot.
// Measurements (28): per leg the foot position relative to the trunk R_WB p_B_foot (= p_foot − p),
// the trunk velocity implied by a stationary foot −R_WB(ω_B × p_B_foot + J q̇) (= v), and the foot
// height (= ground_height + radius), the last only if enabled. A leg's trust t ∈ [0,1] scales its
// process and measurement noise by (1 + (1 − t)·high_suspect_number), as in MIT's estimator.
// Noise parameters are multipliers of MIT's base matrices (dt/20 for position, 9.81·dt/20 for
// velocity, dt for feet; identity for the measurements). Fixed-size, allocation-free, never throws.
#include <array>

#include <Eigen/Dense>

namespace tvmpc::estimation {

struct KalmanParams {
  double process_noise_position = 0.02;
  double process_noise_velocity = 0.02;
  double process_noise_foot = 0.002;
  double sensor_noise_foot_position = 0.001;
  double sensor_noise_foot_velocity = 0.1;
  double sensor_noise_foot_height = 0.001;
  double high_suspect_number = 100.0;
  bool use_foot_height = true;   // flat-ground assumption: stance foot height = ground_height_m
  double ground_height_m = 0.0;  // ground height for that measurement (contact point, not centre)
  double foot_radius_m = 0.0;    // foot point = sphere centre, this far above the contact point
  double initial_position_variance = 1e-4;
  double initial_velocity_variance = 1e-4;
  double initial_foot_variance = 1e-4;
};

struct LegMeasurement {
  std::array<Eigen::Vector3d, 4> p_B_foot{};   // foot point in trunk frame [m]
  // Velocity, relative to the trunk, of the point that is at rest while the foot is in stance: the
  // shank's point at the bottom of the contact sphere (ω_B × p_B_contact + J_contact q̇, trunk frame)
  // [m/s]. The sphere centre itself rolls forward by ω_shank × r n (≈ 0.05 m/s in a 0.6 m/s trot).
  std::array<Eigen::Vector3d, 4> v_B_foot{};
  std::array<double, 4> trust{};               // contact trust per leg 0..1
};

class LegKalmanFilter {
 public:
  using StateVector = Eigen::Matrix<double, 18, 1>;
  using Covariance = Eigen::Matrix<double, 18, 18>;

  explicit LegKalmanFilter(const KalmanParams& params);

  // Starts the filter: trunk at p_W (v = 0), feet at p_W + R_WB p_B_foot.
  void Initialize(const Eigen::Vector3d& p_W, const Eigen::Matrix3d& R_WB, const LegMeasurement& legs);
  // Trunk height such that the mean foot height of trusted stance legs is the ground height.
  Eigen::Vector3d InitialPosition(const Eigen::Vector3d& xy, const Eigen::Matrix3d& R_WB,
                                  const LegMeasurement& legs) const;

  // One predict + update step. Returns false (state unchanged) if dt is not in (0, 0.1].
  bool Step(double dt, const Eigen::Vector3d& accel_W, const Eigen::Matrix3d& R_WB,
            const LegMeasurement& legs);

  bool initialized() const { return initialized_; }
  const StateVector& state() const { return x_; }
  const Covariance& covariance() const { return P_; }
  Eigen::Vector3d position() const { return x_.segment<3>(0); }
  Eigen::Vector3d velocity() const { return x_.segment<3>(3); }
  Eigen::Vector3d foot_position(int leg) const { return x_.segment<3>(6 + 3 * leg); }

 private:
  static constexpr int kMeas = 28;
  KalmanParams params_;
  bool initialized_ = false;
  StateVector x_ = StateVector::Zero();
  Covariance P_ = Covariance::Identity();
  // Workspace (members so Step never allocates).
  Covariance A_, Q_;
  Eigen::Matrix<double, kMeas, 18> H_;
  Eigen::Matrix<double, kMeas, kMeas> R_, S_;
  Eigen::Matrix<double, 18, kMeas> PHt_, K_;
  Eigen::Matrix<double, kMeas, 1> y_, innovation_;
  Eigen::LDLT<Eigen::Matrix<double, kMeas, kMeas>> ldlt_;
};

}  // namespace tvmpc::estimation
