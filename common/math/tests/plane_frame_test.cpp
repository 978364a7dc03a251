// PlaneRotation: a proper rotation with the normal last, first tangent along the world x projected
// into the plane, y fallback for walls facing ±x, for random normals (seeded) and edge cases.
#include <gtest/gtest.h>

#include <random>

#include "common/math/plane_frame.hpp"

namespace tvmpc::math {
namespace {

constexpr double kTol = 1e-12;

void ExpectProperWithNormalLast(const Eigen::Vector3d& normal) {
  const Eigen::Matrix3d r = PlaneRotation(normal);
  EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, kTol) << normal.transpose();
  EXPECT_NEAR(r.determinant(), 1.0, kTol) << normal.transpose();
  EXPECT_NEAR((r.col(2) - normal.normalized()).norm(), 0.0, kTol) << normal.transpose();
}

TEST(PlaneRotation, RandomNormalsGiveProperRotationsWithTangentAlongWorldX) {
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d normal(gauss(rng), gauss(rng), gauss(rng));
    ExpectProperWithNormalLast(3.0 * normal);  // any length
    const Eigen::Matrix3d r = PlaneRotation(normal);
    const Eigen::Vector3d n = normal.normalized();
    const Eigen::Vector3d x_in_plane = (Eigen::Vector3d::UnitX() - n.x() * n).normalized();
    EXPECT_NEAR((r.col(0) - x_in_plane).norm(), 0.0, 1e-9) << normal.transpose();
    EXPECT_NEAR(r.col(1).x(), 0.0, 1e-12) << "tangent2 is normal to world x";
    EXPECT_GT(r.col(0).x(), 0.0);
  }
}

TEST(PlaneRotation, FlatGroundIsIdentity) {
  EXPECT_NEAR((PlaneRotation(Eigen::Vector3d::UnitZ()) - Eigen::Matrix3d::Identity()).norm(), 0.0, kTol);
  EXPECT_NEAR((PlaneRotation(Eigen::Vector3d(0, 0, 2.5)) - Eigen::Matrix3d::Identity()).norm(), 0.0, kTol);
}

TEST(PlaneRotation, SteepButNotWallStillFollowsWorldX) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.98, 0.0, 0.2).normalized();
  const Eigen::Matrix3d r = PlaneRotation(n);
  ExpectProperWithNormalLast(n);
  EXPECT_NEAR((r.col(0) - Eigen::Vector3d(n.z(), 0, -n.x())).norm(), 0.0, 1e-12);
}

TEST(PlaneRotation, WallFacingXFallsBackToWorldY) {
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector3d n(sign, 0.0, 0.0);
    ExpectProperWithNormalLast(n);
    EXPECT_NEAR((PlaneRotation(n).col(0) - Eigen::Vector3d::UnitY()).norm(), 0.0, kTol);
  }
  const Eigen::Vector3d almost(1.0, 1e-8, 1e-8);  // x within 1e-6 of the normal
  ExpectProperWithNormalLast(almost);
  EXPECT_GT(PlaneRotation(almost).col(0).y(), 0.999);
}

}  // namespace
}  // namespace tvmpc::math
