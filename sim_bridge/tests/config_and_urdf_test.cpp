// Setup errors name the file and the key/element: sim config keys, enums, and URDF structure.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "common/config/yaml_config.hpp"
#include "sim_bridge/integrator_factory.hpp"
#include "sim_bridge/sim_core.hpp"
#include "sim_bridge/tests/sim_test_util.hpp"

namespace tvmpc::sim {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = std::string(TVMPC_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The shipped config with `from` replaced by `to`, written next to the build (absolute paths).
std::string EditedConfig(const std::string& name, const std::string& from, const std::string& to) {
  std::string yaml = ReadFile(testing::SourcePath("configs/sim_bridge.yaml"));
  const size_t at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) yaml.replace(at, from.size(), to);
  return WriteFile(name, yaml);
}

void ExpectConfigError(const std::string& path, const std::string& needle) {
  try {
    LoadSimConfig(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(SimConfigLoad, ShippedConfigLoadsWithResolvedPaths) {
  const SimConfig c = LoadSimConfig(testing::SourcePath("configs/sim_bridge.yaml"));
  EXPECT_EQ(c.urdf_file, testing::SourcePath("configs/robot/mini_cheetah.urdf"));
  EXPECT_EQ(c.terrain_file, testing::SourcePath("configs/terrain/flat.yaml"));
  EXPECT_EQ(c.time.tick_s, 0.002);
  EXPECT_EQ(c.motor.torque_limit_nm[5], 26.0);  // FL knee
  EXPECT_EQ(c.motor.max_speed_rad_s[11], 25.7);
}

TEST(SimConfigLoad, BadValuesNameTheKey) {
  ExpectConfigError(EditedConfig("sim_bad_mode.yaml", "mode: realtime", "mode: fast"), "time.mode");
  ExpectConfigError(EditedConfig("sim_bad_tick.yaml", "tick_s: 0.002", "tick_s: -0.002"), "time.tick_s");
  ExpectConfigError(EditedConfig("sim_bad_key.yaml", "noise_seed: 1", "noise_seed: 1\nnoise_sed: 2"), "noise_sed");
  ExpectConfigError(EditedConfig("sim_bad_vec.yaml", "torque_limit_nm: [17.0, 17.0, 26.0]", "torque_limit_nm: [17.0, 26.0]"),
                    "motor.torque_limit_nm");
  // Integrator: the fixed step must suit the method and divide the 2 ms tick.
  ExpectConfigError(EditedConfig("sim_bad_step.yaml", "fixed_step_s: 2.0e-4", "fixed_step_s: 3.0e-4"),
                    "integrator.fixed_step_s");
  ExpectConfigError(EditedConfig("sim_bad_step0.yaml", "fixed_step_s: 2.0e-4", "fixed_step_s: 0.0"),
                    "integrator.fixed_step_s");
  ExpectConfigError(EditedConfig("sim_bad_cpodes.yaml", "method: semi_explicit_euler", "method: cpodes"),
                    "integrator.fixed_step_s");
  ExpectConfigError(EditedConfig("sim_bad_method.yaml", "method: semi_explicit_euler", "method: rk4"),
                    "integrator.method");
}

TEST(SimConfigLoad, IntegratorSpecsOverrideTheConfig) {
  IntegratorConfig c;
  std::string error;
  ASSERT_TRUE(ParseIntegratorSpec("cpodes", 0.002, &c, &error)) << error;
  EXPECT_EQ(c.method, IntegratorMethod::kCpodes);
  EXPECT_EQ(c.fixed_step_s, 0.0);
  ASSERT_TRUE(ParseIntegratorSpec("runge_kutta_3:2.5e-4:1e-4", 0.002, &c, &error)) << error;
  EXPECT_EQ(c.method, IntegratorMethod::kRungeKutta3);
  EXPECT_EQ(c.fixed_step_s, 2.5e-4);
  EXPECT_EQ(c.accuracy, 1e-4);
  EXPECT_TRUE(c.implicit_contact_damping);
  ASSERT_TRUE(ParseIntegratorSpec("semi_explicit_euler:1e-4::explicit", 0.002, &c, &error)) << error;
  EXPECT_EQ(c.fixed_step_s, 1e-4);
  EXPECT_EQ(c.accuracy, 1e-4);  // empty ACCURACY keeps the previous value
  EXPECT_FALSE(c.implicit_contact_damping);
  ASSERT_TRUE(ParseIntegratorSpec("semi_explicit_euler:2e-4:1e-3:implicit", 0.002, &c, &error)) << error;
  EXPECT_TRUE(c.implicit_contact_damping);
  for (const char* bad : {"rk4", "cpodes:1e-4", "semi_explicit_euler", "verlet:3e-4", "verlet:x", "a:b:c:d",
                          "semi_explicit_euler:2e-4::implicitly", "semi_explicit_euler:2e-4:1e-3:explicit:x"}) {
    const IntegratorConfig before = c;
    EXPECT_FALSE(ParseIntegratorSpec(bad, 0.002, &c, &error)) << bad;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
    EXPECT_EQ(c.method, before.method) << bad;  // unchanged on error
  }
}

TEST(SimUrdf, MissingFootAndMissingFileNameTheProblem) {
  std::string urdf = ReadFile(testing::SourcePath("configs/robot/mini_cheetah.urdf"));
  // Drop the HL foot's sphere collision.
  const size_t link = urdf.find("<link name=\"HL_foot\">");
  ASSERT_NE(link, std::string::npos);
  const size_t begin = urdf.find("<collision>", link);
  const size_t end = urdf.find("</collision>", begin) + std::string("</collision>").size();
  urdf.erase(begin, end - begin);
  SimConfig c = testing::TestConfig();
  c.urdf_file = WriteFile("sim_no_foot.urdf", urdf);
  try {
    SimCore sim(c, FlatTerrain(0.8));
    ADD_FAILURE() << "URDF without HL foot accepted";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sim_no_foot.urdf"), std::string::npos) << what;
    EXPECT_NE(what.find("HL_shank"), std::string::npos) << what;
    EXPECT_NE(what.find("foot"), std::string::npos) << what;
  }
  c.urdf_file = std::string(TVMPC_BINARY_DIR) + "/does_not_exist.urdf";
  EXPECT_THROW(SimCore(c, FlatTerrain(0.8)), std::runtime_error);
}

}  // namespace
}  // namespace tvmpc::sim
