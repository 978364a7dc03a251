// The leg/IMU Kalman filter on synthetic data generated from exactly the filter's own
// linear-Gaussian model (seeded): the estimate converges, and its errors are consistent with its
// covariance (mean normalized estimation error squared ≈ the state dimension).
#include <random>

#include <gtest/gtest.h>

#include "common/estimation/leg_kalman_filter.hpp"
#include "common/service/allocation_counter.hpp"

namespace tvmpc::estimation {
namespace {

struct Truth {
  Eigen::Vector3d p, v;
  std::array<Eigen::Vector3d, 4> feet;
};

Eigen::Matrix3d BodyRotation(double t) {
  return (Eigen::AngleAxisd(0.3 * std::sin(0.7 * t), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(0.1 * std::sin(1.3 * t), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(0.05 * std::cos(0.9 * t), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Runs the matched-model experiment; returns the mean NEES over the second half.
double RunMatched(const KalmanParams& params, unsigned seed, double* final_pos_err, double* final_vel_err) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double dt = 0.002;
  Truth truth;
  truth.p = Eigen::Vector3d(0, 0, 0.3);
  truth.v = Eigen::Vector3d::Zero();
  const std::array<Eigen::Vector3d, 4> hips = {Eigen::Vector3d(0.19, -0.11, 0), Eigen::Vector3d(0.19, 0.11, 0),
                                               Eigen::Vector3d(-0.19, -0.11, 0), Eigen::Vector3d(-0.19, 0.11, 0)};
  for (int i = 0; i < 4; ++i) truth.feet[i] = Eigen::Vector3d(hips[i].x(), hips[i].y(), 0.02);

  const double qp = dt / 20.0 * params.process_noise_position;
  const double qv = 9.81 * dt / 20.0 * params.process_noise_velocity;
  const double qf = dt * params.process_noise_foot;
  LegKalmanFilter kf(params);
  LegMeasurement meas;
  meas.trust = {1, 1, 1, 1};
  auto measure = [&](double t) {
    const Eigen::Matrix3d R = BodyRotation(t);
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector3d noise_p(normal(rng), normal(rng), normal(rng));
      Eigen::Vector3d noise_v(normal(rng), normal(rng), normal(rng));
      meas.p_B_foot[i] = R.transpose() * (truth.feet[i] - truth.p + std::sqrt(params.sensor_noise_foot_position) * noise_p);
      meas.v_B_foot[i] = R.transpose() * (-truth.v + std::sqrt(params.sensor_noise_foot_velocity) * noise_v);
    }
    return R;
  };
  Eigen::Matrix3d R = measure(0.0);
  // Start from a deliberately wrong position with a covariance that covers the error.
  kf.Initialize(truth.p + Eigen::Vector3d(0.005, -0.005, 0.004), R, meas);
  double nees_sum = 0.0;
  int nees_count = 0;
  const int steps = 4000;
  for (int k = 1; k <= steps; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d a(0.5 * std::sin(2.0 * t), 0.3 * std::cos(1.5 * t), 0.2 * std::sin(3.0 * t));
    truth.p += dt * truth.v + std::sqrt(qp) * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    truth.v += dt * a + std::sqrt(qv) * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    for (auto& f : truth.feet) f += std::sqrt(qf) * Eigen::Vector3d(normal(rng), normal(rng), normal(rng));
    R = measure(t);
    EXPECT_TRUE(kf.Step(dt, a, R, meas));
    if (k > steps / 2) {
      Eigen::Matrix<double, 18, 1> e;
      e.segment<3>(0) = kf.position() - truth.p;
      e.segment<3>(3) = kf.velocity() - truth.v;
      for (int i = 0; i < 4; ++i) e.segment<3>(6 + 3 * i) = kf.foot_position(i) - truth.feet[i];
      nees_sum += e.dot(kf.covariance().ldlt().solve(e));
      ++nees_count;
    }
  }
  *final_pos_err = (kf.position() - truth.p).norm();
  *final_vel_err = (kf.velocity() - truth.v).norm();
  return nees_sum / nees_count;
}

TEST(LegKalmanFilter, ConvergesAndIsConsistentWithItsCovariance) {
  KalmanParams params;
  params.use_foot_height = false;  // the synthetic feet random-walk, so no fixed ground height
  params.initial_position_variance = 1e-4;
  params.initial_velocity_variance = 1e-2;
  params.initial_foot_variance = 1e-4;
  for (unsigned seed : {1u, 2u, 3u}) {
    double pos_err = 0, vel_err = 0;
    const double nees = RunMatched(params, seed, &pos_err, &vel_err);
    // 18-dimensional state: E[NEES] = 18. The time average over 2000 correlated samples is well
    // inside [14, 23] for a consistent filter; an over/under-confident one lands far outside.
    EXPECT_GT(nees, 14.0) << "seed " << seed;
    EXPECT_LT(nees, 23.0) << "seed " << seed;
    EXPECT_LT(vel_err, 0.05) << "seed " << seed;
    EXPECT_LT(pos_err, 0.2) << "seed " << seed;  // position is a random walk in this model
    std::printf("seed %u: mean NEES %.2f (expect 18), |e_p| %.4f m, |e_v| %.4f m/s\n", seed, nees, pos_err,
                vel_err);
  }
}

// Four feet at the nominal stance corners, `foot_z` below the trunk (trunk frame), trusted, at rest.
LegMeasurement StanceFeet(double foot_z) {
  LegMeasurement meas;
  meas.trust = {1, 1, 1, 1};
  for (int i = 0; i < 4; ++i) meas.p_B_foot[i] = Eigen::Vector3d(i < 2 ? 0.19 : -0.19, i % 2 ? 0.11 : -0.11, foot_z);
  for (auto& v : meas.v_B_foot) v.setZero();
  return meas;
}

TEST(LegKalmanFilter, FootHeightAnchorsTrunkHeightOnFlatGround) {
  KalmanParams params;
  params.use_foot_height = true;
  params.foot_radius_m = 0.02;
  LegKalmanFilter kf(params);
  const double height = 0.29;
  LegMeasurement meas = StanceFeet(0.02 - height);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d p0 = kf.InitialPosition(Eigen::Vector3d::Zero(), R, meas);
  EXPECT_NEAR(p0.z(), height, 1e-12);
  kf.Initialize(p0 + Eigen::Vector3d(0, 0, 0.03), R, meas);  // 3 cm wrong at start
  // Accelerometer biased by 0.05 m/s² upwards: without the foot-height measurement the height
  // would follow the feet it was initialized with.
  for (int k = 0; k < 2000; ++k) kf.Step(0.002, Eigen::Vector3d(0, 0, 0.05), R, meas);
  EXPECT_NEAR(kf.position().z(), height, 0.005);
  EXPECT_NEAR(kf.velocity().norm(), 0.0, 0.01);
}

TEST(LegKalmanFilter, UntrustedLegsDoNotPullTheEstimate) {
  KalmanParams params;
  params.use_foot_height = false;
  LegKalmanFilter kf(params);
  LegMeasurement meas = StanceFeet(-0.27);
  meas.trust = {1, 1, 1, 0};
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  kf.Initialize(Eigen::Vector3d(0, 0, 0.29), R, meas);
  // The swing leg (3) reports a wild velocity: it must barely move the trunk velocity estimate.
  meas.v_B_foot[3] = Eigen::Vector3d(2.0, -1.0, 1.5);
  for (int k = 0; k < 500; ++k) kf.Step(0.002, Eigen::Vector3d::Zero(), R, meas);
  EXPECT_LT(kf.velocity().norm(), 0.05);
}

// A leap's flight: all legs untrusted, the trunk ballistic (accelerometer: gravity removed, so zero), legs folded
// at a fixed pose. The foot-height rows must not pull the trunk down towards the ground: the estimate follows the
// ballistic truth. (With those rows at "suspect" noise it fell 12 cm behind in 0.3 s.)
TEST(LegKalmanFilter, FlightWithoutContactFollowsTheBallisticTrunk) {
  KalmanParams params;
  params.use_foot_height = true;
  params.foot_radius_m = 0.02;
  LegKalmanFilter kf(params);
  LegMeasurement meas = StanceFeet(-0.27);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  kf.Initialize(Eigen::Vector3d(0, 0, 0.29), R, meas);
  for (int k = 0; k < 200; ++k) kf.Step(0.002, Eigen::Vector3d::Zero(), R, meas);  // settle in stance
  // Lift-off at 1 m/s forward, 2 m/s up; the legs stay folded (zero velocity relative to the trunk).
  meas.trust = {0, 0, 0, 0};
  Eigen::Vector3d p = kf.position(), v(1.0, 0.0, 2.0);
  const Eigen::Vector3d g(0, 0, -9.81);
  // The filter's velocity is set by the stance phase (zero): feed the push-off as a short acceleration burst.
  for (int k = 0; k < 20; ++k) kf.Step(0.002, v / 0.04, R, meas);
  p = kf.position();
  v = kf.velocity();
  for (int k = 0; k < 150; ++k) {
    kf.Step(0.002, g, R, meas);
    p += 0.002 * v + 0.5 * 0.002 * 0.002 * g;
    v += 0.002 * g;
  }
  EXPECT_NEAR(kf.position().z(), p.z(), 0.01);
  EXPECT_NEAR(kf.velocity().z(), v.z(), 0.05);
}

TEST(LegKalmanFilter, RejectsBadTimeStepAndDoesNotAllocate) {
  KalmanParams params;
  LegKalmanFilter kf(params);
  LegMeasurement meas;
  meas.trust = {1, 1, 1, 1};
  for (int i = 0; i < 4; ++i) meas.p_B_foot[i] = Eigen::Vector3d(0.1 * i, 0.05, -0.27);
  for (auto& v : meas.v_B_foot) v.setZero();
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  EXPECT_FALSE(kf.Step(0.002, Eigen::Vector3d::Zero(), R, meas));  // not initialized
  kf.Initialize(Eigen::Vector3d(0, 0, 0.29), R, meas);
  const auto before = kf.state();
  EXPECT_FALSE(kf.Step(0.0, Eigen::Vector3d::Zero(), R, meas));
  EXPECT_FALSE(kf.Step(-0.01, Eigen::Vector3d::Zero(), R, meas));
  EXPECT_FALSE(kf.Step(0.5, Eigen::Vector3d::Zero(), R, meas));
  EXPECT_EQ(kf.state(), before);
  kf.Step(0.002, Eigen::Vector3d::Zero(), R, meas);  // warm-up
  const int64_t allocations = tvmpc::testing::AllocationCount();
  const int64_t heap = tvmpc::testing::HeapAllocationCount();
  for (int k = 0; k < 100; ++k) kf.Step(0.002, Eigen::Vector3d(0.1, 0, 0), R, meas);
  EXPECT_EQ(tvmpc::testing::AllocationCount() - allocations, 0);
  if (heap >= 0) {
    EXPECT_EQ(tvmpc::testing::HeapAllocationCount() - heap, 0);  // Eigen temporaries too
  }
}

}  // namespace
}  // namespace tvmpc::estimation
