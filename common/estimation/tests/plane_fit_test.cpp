#include "common/estimation/plane_fit.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace tvmpc::estimation {
namespace {

constexpr double kDeg = M_PI / 180.0;

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

TEST(PlaneFit, TwentyDegreeSlopeFromNoisyWalkingFootholds) {
  // Plane pitched 20° (rising along x) and yawed 30°, through (0, 0, 0.1).
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-20 * kDeg, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const Eigen::Vector3d normal = R.col(2);
  const Eigen::Vector3d origin(0, 0, 0.1);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.003);  // 3 mm foot-position noise
  PlaneFit fit(PlaneFitParams{});
  const double hip_x[4] = {0.19, 0.19, -0.19, -0.19}, hip_y[4] = {-0.11, 0.11, -0.11, 0.11};
  for (int step = 0; step < 6; ++step) {
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d local(hip_x[leg] + 0.08 * step, hip_y[leg], 0.0);
      const Eigen::Vector3d p = origin + R * local + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      fit.AddStancePoint(leg, p);
    }
  }
  const Plane& plane = fit.Fit();
  EXPECT_EQ(fit.num_points(), 12);
  EXPECT_LT(AngleBetween(plane.normal, normal), 2.0 * kDeg) << plane.normal.transpose();
  EXPECT_NEAR(plane.offset, normal.dot(origin), 0.01);
  EXPECT_GT(plane.quality, 0.5);
  std::printf("20 deg slope: normal error %.3f deg, quality %.2f\n", AngleBetween(plane.normal, normal) / kDeg,
              plane.quality);
}

TEST(PlaneFit, DegenerateInputsKeepThePreviousPlaneWithZeroQuality) {
  PlaneFit fit(PlaneFitParams{});
  fit.AddStancePoint(0, Eigen::Vector3d(0, 0, 0));
  fit.AddStancePoint(1, Eigen::Vector3d(0.2, 0, 0));
  EXPECT_EQ(fit.Fit().quality, 0.0);  // 2 points
  EXPECT_EQ(fit.plane().normal, Eigen::Vector3d::UnitZ());
  // Four points on a flat square: a good fit.
  fit.AddStancePoint(2, Eigen::Vector3d(0, 0.2, 0));
  fit.AddStancePoint(3, Eigen::Vector3d(0.2, 0.2, 0));
  EXPECT_GT(fit.Fit().quality, 0.9);
  // Collinear points only: the fitted plane is kept, quality 0.
  PlaneFit line(PlaneFitParams{});
  for (int leg = 0; leg < 4; ++leg) line.AddStancePoint(leg, Eigen::Vector3d(0.1 * leg, 0.0, 0.05 * leg));
  EXPECT_EQ(line.Fit().quality, 0.0);
  // NaN points are ignored.
  line.AddStancePoint(0, Eigen::Vector3d(NAN, 0, 0));
  EXPECT_EQ(line.num_points(), 4);
}

}  // namespace
}  // namespace tvmpc::estimation
