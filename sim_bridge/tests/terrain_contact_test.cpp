// Terrain geometry, terrain file loading and the contact force law (pure functions).
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "common/config/yaml_config.hpp"
#include "sim_bridge/contact_model.hpp"
#include "sim_bridge/terrain.hpp"
#include "sim_bridge/tests/sim_test_util.hpp"

namespace tvmpc::sim {
namespace {

TEST(Terrain, HalfSpaceDepthAlongTiltedNormal) {
  TerrainSurface s;
  s.R_WS = RotationFromRpy(Eigen::Vector3d(0.0, 0.3, 0.0));
  const Eigen::Vector3d n = s.R_WS.col(2);
  SurfaceContact c;
  // Sphere centre 1 cm above the plane along its normal, radius 2 cm: 1 cm deep.
  EXPECT_TRUE(SphereSurfaceContact(s, 0.01 * n + Eigen::Vector3d(0.3, 0.2, 0.0).cross(n), 0.02, &c));
  EXPECT_NEAR(c.depth_m, 0.01, 1e-12);
  EXPECT_NEAR((c.normal_W - n).norm(), 0.0, 1e-12);
  EXPECT_FALSE(SphereSurfaceContact(s, 0.03 * n, 0.02, &c));
  EXPECT_NEAR(c.depth_m, -0.01, 1e-12);
}

TEST(Terrain, BoxFaceEdgeAndInside) {
  TerrainSurface s;
  s.shape = SurfaceShape::kBox;
  s.p_W = Eigen::Vector3d(1.0, 0.0, 0.05);
  s.half_extent_m = Eigen::Vector3d(0.2, 1.0, 0.05);
  SurfaceContact c;
  ASSERT_TRUE(SphereSurfaceContact(s, Eigen::Vector3d(1.0, 0.0, 0.115), 0.02, &c));  // on top
  EXPECT_NEAR(c.depth_m, 0.005, 1e-12);
  EXPECT_NEAR(c.normal_W.z(), 1.0, 1e-12);
  // Against the front edge (x = 0.8, z = 0.1) at 45 degrees, 1 cm from the edge.
  const double d = 0.01 / std::sqrt(2.0);
  ASSERT_TRUE(SphereSurfaceContact(s, Eigen::Vector3d(0.8 - d, 0.0, 0.1 + d), 0.02, &c));
  EXPECT_NEAR(c.depth_m, 0.01, 1e-12);
  EXPECT_NEAR(c.normal_W.x(), -std::sqrt(0.5), 1e-12);
  // Centre inside, nearest face is the top: pushed out upward.
  ASSERT_TRUE(SphereSurfaceContact(s, Eigen::Vector3d(1.0, 0.0, 0.09), 0.02, &c));
  EXPECT_NEAR(c.depth_m, 0.03, 1e-12);
  EXPECT_NEAR(c.normal_W.z(), 1.0, 1e-12);
}

TEST(Terrain, HeightAndNormalOfValleyAndSteps) {
  const Terrain valley = LoadTerrain(testing::SourcePath("configs/terrain/v_valley.yaml"));
  ASSERT_EQ(valley.surfaces.size(), 2u);
  double h = 0.0;
  Eigen::Vector3d n;
  ASSERT_TRUE(TerrainHeightAndNormal(valley, 0.3, 0.2, &h, &n));
  const double t = std::tan(20.0 * M_PI / 180.0);
  EXPECT_NEAR(h, 0.2 * t, 1e-9);
  EXPECT_LT(n.y(), 0.0);  // the wall on the +y side faces towards the valley line
  ASSERT_TRUE(TerrainHeightAndNormal(valley, 0.3, -0.1, &h, &n));
  EXPECT_NEAR(h, 0.1 * t, 1e-9);
  EXPECT_GT(n.y(), 0.0);
  const Terrain steps = LoadTerrain(testing::SourcePath("configs/terrain/steps.yaml"));
  ASSERT_TRUE(TerrainHeightAndNormal(steps, 1.7, 0.0, &h, &n));
  EXPECT_NEAR(h, 0.12, 1e-9);
  ASSERT_TRUE(TerrainHeightAndNormal(steps, 0.0, 0.0, &h, &n));
  EXPECT_NEAR(h, 0.0, 1e-9);
  for (const char* f : {"flat", "slope_15deg", "leap"}) {
    EXPECT_NO_THROW(LoadTerrain(testing::SourcePath(std::string("configs/terrain/") + f + ".yaml"))) << f;
  }
}

TEST(Terrain, BadFilesNameTheKey) {
  const std::string path = std::string(TVMPC_BINARY_DIR) + "/sim_bad_terrain.yaml";
  {
    std::ofstream f(path);
    f << "name: bad\nsurfaces:\n  - shape: box\n    center_m: [0, 0, 0]\n    size_m: [1, -1, 1]\n"
         "    friction: 0.5\n";
  }
  try {
    LoadTerrain(path);
    FAIL() << "negative box size accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("size_m"), std::string::npos) << e.what();
  }
  {
    std::ofstream f(path);
    f << "name: bad\nsurfaces:\n  - shape: half_space\n    point_m: [0, 0, 0]\n    friction: 0.5\n"
         "    frction: 0.5\n";
  }
  try {
    LoadTerrain(path);
    FAIL() << "unknown key accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("frction"), std::string::npos) << e.what();
  }
}

TEST(ContactLaw, NormalForceIsZeroWithoutPenetrationAndHuntCrossleyInside) {
  ContactParams p;
  ContactKinematics k;
  k.depth_m = 0.0;
  k.depth_rate_m_s = 1.0;
  EXPECT_EQ(EvaluateContactForce(k, 0.8, p).f_W.norm(), 0.0);
  k.depth_m = -1e-6;
  EXPECT_EQ(EvaluateContactForce(k, 0.8, p).normal_force_n, 0.0);
  k.depth_m = 1e-3;
  k.depth_rate_m_s = 0.1;
  const double expected = p.stiffness_n_per_m1_5 * std::pow(1e-3, 1.5) * (1 + 1.5 * p.dissipation_s_per_m * 0.1);
  EXPECT_NEAR(EvaluateContactForce(k, 0.8, p).normal_force_n, expected, 1e-9);
  k.depth_rate_m_s = -10.0;  // separating fast: no pulling force
  EXPECT_EQ(EvaluateContactForce(k, 0.8, p).normal_force_n, 0.0);
}

// The implicit damping scale makes one explicit velocity step with the scaled damper equal to the exact decay of the
// damper alone over the step (v+ = v e^-x, x = h b / m), stable where the plain explicit step is not (x > 2).
TEST(ContactLaw, ImplicitDampingScaleGivesTheExactDecayOfTheDamperOverOneStep) {
  ContactParams p;
  const double depth = 2e-3, mass = 0.02, h = 2e-4;
  const double elastic = p.stiffness_n_per_m1_5 * std::pow(depth, 1.5);
  const double b = 1.5 * p.dissipation_s_per_m * elastic;
  const double x = h * b / mass;
  ASSERT_GT(x, 2.0);  // the plain explicit damper step diverges at this depth: |1 - x| > 1
  ContactKinematics k;
  k.depth_m = depth;
  k.depth_rate_m_s = 0.05;  // approaching
  k.damping_scale = ImplicitDampingScale(depth, 1.0 / mass, h, p);
  EXPECT_NEAR(k.damping_scale, (1.0 - std::exp(-x)) / x, 1e-12);
  const double damping_force = EvaluateContactForce(k, 0.8, p).normal_force_n - elastic;
  const double v = -k.depth_rate_m_s;  // normal velocity of the sphere (outward normal)
  const double v_next = v + h * damping_force / mass;
  EXPECT_NEAR(v_next, v * std::exp(-x), 1e-12);
  // The plain law wherever the step or the mass is unknown, and without penetration.
  EXPECT_EQ(ImplicitDampingScale(depth, 1.0 / mass, 0.0, p), 1.0);
  EXPECT_EQ(ImplicitDampingScale(depth, 0.0, h, p), 1.0);
  EXPECT_EQ(ImplicitDampingScale(-1e-4, 1.0 / mass, h, p), 1.0);
  // Small steps leave the law nearly unchanged (factor 1 - x/2 + ...).
  EXPECT_NEAR(ImplicitDampingScale(depth, 1.0 / mass, 1e-7, p), 1.0 - 0.5 * 1e-7 * b / mass, 1e-6);
}

TEST(ContactLaw, BristleSticksBelowTheCapAndSlipsAtIt) {
  ContactParams p;
  ContactKinematics k;
  k.depth_m = 1e-3;
  k.anchored = true;
  k.stretch_W = Eigen::Vector3d(1e-4, 0.0, 0.0);
  const ContactForceResult stick = EvaluateContactForce(k, 0.8, p);
  EXPECT_FALSE(stick.sliding);
  EXPECT_NEAR(stick.f_W.x(), -p.tangential_stiffness_n_per_m * 1e-4, 1e-9);
  k.stretch_W = Eigen::Vector3d(0.0, 0.05, 0.0);
  const ContactForceResult slip = EvaluateContactForce(k, 0.5, p);
  EXPECT_TRUE(slip.sliding);
  EXPECT_NEAR(slip.f_W.y(), -0.5 * slip.normal_force_n, 1e-9);
  const Eigen::Vector3d kept = UpdateAnchorStretch(k.stretch_W, slip.normal_force_n, 0.5, p);
  EXPECT_NEAR(p.tangential_stiffness_n_per_m * kept.norm(), 0.5 * slip.normal_force_n, 1e-9);
  EXPECT_EQ(UpdateAnchorStretch(Eigen::Vector3d(1e-5, 0, 0), slip.normal_force_n, 0.5, p).x(), 1e-5);
  // Unanchored: regularised Coulomb, opposing the sliding velocity, never above the cap.
  k.anchored = false;
  k.v_t_W = Eigen::Vector3d(1.0, 0.0, 0.0);
  const ContactForceResult coulomb = EvaluateContactForce(k, 0.5, p);
  EXPECT_LT(coulomb.f_W.x(), 0.0);
  EXPECT_LE(std::abs(coulomb.f_W.x()), 0.5 * coulomb.normal_force_n + 1e-12);
  EXPECT_GT(std::abs(coulomb.f_W.x()), 0.49 * coulomb.normal_force_n);
}

}  // namespace
}  // namespace tvmpc::sim
