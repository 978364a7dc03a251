// Swing trajectories: boundary conditions (C² against the stance hold), derivative consistency, apex along the
// terrain normal and refreshed footholds without a jump.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/gait/swing_trajectory.hpp"
#include "common/gait/terrain_plane.hpp"

namespace tvmpc::gait {
namespace {

struct Sample {
  Eigen::Vector3d p, v, a;
};
Sample At(const SwingTrajectory& s, double t) {
  Sample out;
  s.Evaluate(t, &out.p, &out.v, &out.a);
  return out;
}

TEST(QuinticSegment, MatchesAllSixBoundaryConditions) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rand3 = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d p0 = rand3(), v0 = rand3(), a0 = rand3(), p1 = rand3(), v1 = rand3(), a1 = rand3();
    const double t0 = u(rng), T = 0.1 + std::abs(u(rng));
    const QuinticSegment q = QuinticSegment::Make(t0, T, p0, v0, a0, p1, v1, a1);
    Eigen::Vector3d p, v, a;
    q.Evaluate(t0, &p, &v, &a);
    EXPECT_NEAR((p - p0).norm(), 0, 1e-12);
    EXPECT_NEAR((v - v0).norm(), 0, 1e-11);
    EXPECT_NEAR((a - a0).norm(), 0, 1e-10);
    q.Evaluate(t0 + T, &p, &v, &a);
    EXPECT_NEAR((p - p1).norm(), 0, 1e-10);
    EXPECT_NEAR((v - v1).norm(), 0, 1e-9);
    EXPECT_NEAR((a - a1).norm(), 0, 1e-8);
  }
}

TEST(SwingTrajectory, EndsAtRestAndDerivativesAreConsistent) {
  SwingTrajectory s;
  const Eigen::Vector3d p0(0.1, -0.2, 0.0), p1(0.25, -0.18, 0.02);
  s.Reset(p0, p1, 1.0, 0.13, 0.06, Eigen::Vector3d::UnitZ());
  const Sample start = At(s, 1.0), end = At(s, 1.13);
  EXPECT_NEAR((start.p - p0).norm(), 0, 1e-12);
  EXPECT_NEAR((end.p - p1).norm(), 0, 1e-12);
  EXPECT_LT(start.v.norm() + start.a.norm() + end.v.norm() + end.a.norm(), 1e-9) << "C² with the stance hold";
  // Acceleration leaves zero continuously (it grows linearly from the lift-off).
  EXPECT_LT(At(s, 1.0 + 1e-6).a.norm(), 0.05);
  EXPECT_GT(At(s, 1.0 + 1e-3).a.norm(), 1.0);
  // Held outside the swing.
  EXPECT_NEAR((At(s, 0.5).p - p0).norm(), 0, 1e-12);
  EXPECT_NEAR((At(s, 2.0).p - p1).norm(), 0, 1e-12);
  EXPECT_EQ(At(s, 2.0).v, Eigen::Vector3d::Zero());
  // Central differences inside.
  const double h = 1e-6;
  for (double t = 1.01; t < 1.125; t += 0.01) {
    const Sample c = At(s, t), lo = At(s, t - h), hi = At(s, t + h);
    EXPECT_NEAR(((hi.p - lo.p) / (2 * h) - c.v).norm(), 0, 1e-6) << t;
    EXPECT_NEAR(((hi.v - lo.v) / (2 * h) - c.a).norm(), 0, 1e-4) << t;
  }
}

TEST(SwingTrajectory, ApexHeightMeasuredAlongTheTerrainNormal) {
  const double theta = 0.35;  // slope about world y
  TerrainPlane plane;
  plane.normal_world = Eigen::Vector3d(-std::sin(theta), 0.0, std::cos(theta));
  const Eigen::Vector3d p0 = ProjectOntoPlane(plane, Eigen::Vector3d(0.0, 0.1, 0.0));
  const Eigen::Vector3d p1 = ProjectOntoPlane(plane, Eigen::Vector3d(0.2, 0.12, 0.0));
  SwingTrajectory s;
  s.Reset(p0, p1, 0.0, 0.2, 0.08, plane.normal_world);
  double max_height = -1;
  for (int i = 0; i <= 200; ++i) max_height = std::max(max_height, DistanceAbovePlane(plane, At(s, 0.001 * i).p));
  EXPECT_NEAR(DistanceAbovePlane(plane, At(s, 0.1).p), 0.08, 1e-12);
  EXPECT_NEAR(max_height, 0.08, 1e-12);
  // Vertical height at mid-swing is larger than the normal height on a slope (would be 0.08 on flat ground).
  const Eigen::Vector3d mid = At(s, 0.1).p;
  EXPECT_GT(mid.z() - PlaneHeightAt(plane, mid.x(), mid.y()), 0.08 + 1e-3);
}

TEST(SwingTrajectory, RefreshedFootholdHasNoJump) {
  SwingTrajectory s;
  const Eigen::Vector3d p0(0, 0, 0), p1(0.2, 0.0, 0.0), p1_new(0.26, 0.03, 0.01);
  s.Reset(p0, p1, 0.0, 0.2, 0.06, Eigen::Vector3d::UnitZ());
  const double t_refresh = 0.083;
  const Sample before = At(s, t_refresh);
  s.UpdateFoothold(p1_new, t_refresh);
  const Sample after = At(s, t_refresh);
  EXPECT_NEAR((after.p - before.p).norm(), 0, 1e-12);
  EXPECT_NEAR((after.v - before.v).norm(), 0, 1e-10);
  EXPECT_NEAR((after.a - before.a).norm(), 0, 1e-8);
  const Sample end = At(s, 0.2);
  EXPECT_NEAR((end.p - p1_new).norm(), 0, 1e-12);
  EXPECT_LT(end.v.norm() + end.a.norm(), 1e-8);
  EXPECT_EQ(s.foothold(), p1_new);
  // Refresh again later: still continuous.
  const Sample before2 = At(s, 0.15);
  s.UpdateFoothold(p1, 0.15);
  EXPECT_NEAR((At(s, 0.15).p - before2.p).norm(), 0, 1e-12);
  EXPECT_NEAR((At(s, 0.2).p - p1).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace tvmpc::gait
