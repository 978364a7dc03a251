// The `robot_model:` YAML section: path resolution, enum, defaults, strict errors.

#include <gtest/gtest.h>

#include "common/model/model_config.hpp"
#include "common/model/tests/model_test_support.hpp"

namespace tvmpc::model::test {
namespace {

config::Node Section(const std::string& yaml) {
  return config::Node::FromString(yaml, std::string(TVMPC_SOURCE_DIR) + "/configs/test.yaml");
}

TEST(ModelConfigTest, ResolvesUrdfRelativeToYamlAndLoads) {
  const config::Node root = Section(
      "robot_model:\n  urdf_file: robot/mini_cheetah.urdf\n  rotor_armature: mini_cheetah\n");
  const RobotModelConfig c = ReadRobotModelConfig(root.Child("robot_model"));
  root.Finish();
  EXPECT_EQ(c.urdf_file, UrdfPath());
  EXPECT_EQ(c.rotor_armature, RotorArmature::kMiniCheetah);
  EXPECT_DOUBLE_EQ(c.gravity_m_s2, 9.81);
  const RobotModel m = LoadRobotModel(c);
  EXPECT_NEAR(m.joints[2].armature_kgm2, kMiniCheetahRotorArmatureKgm2[2], 1e-15);
  EXPECT_DOUBLE_EQ(m.gravity_W.z(), -9.81);
}

TEST(ModelConfigTest, GravityOverrideAndNoArmature) {
  const config::Node root = Section(
      "robot_model:\n  urdf_file: /abs/x.urdf\n  rotor_armature: none\n  gravity_m_s2: 0\n");
  const RobotModelConfig c = ReadRobotModelConfig(root.Child("robot_model"));
  EXPECT_EQ(c.urdf_file, "/abs/x.urdf");
  EXPECT_EQ(ToOptions(c).gravity_W.norm(), 0.0);
  EXPECT_EQ(ToOptions(c).joint_armature_kgm2[1], 0.0);
}

TEST(ModelConfigTest, RejectsUnknownArmatureAndUnknownKeys) {
  const config::Node bad_enum =
      Section("robot_model:\n  urdf_file: a.urdf\n  rotor_armature: yes\n");
  try {
    ReadRobotModelConfig(bad_enum.Child("robot_model"));
    ADD_FAILURE();
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_armature"), std::string::npos) << e.what();
  }
  const config::Node extra =
      Section("robot_model:\n  urdf_file: a.urdf\n  rotor_armature: none\n  armature: 1\n");
  ReadRobotModelConfig(extra.Child("robot_model"));
  EXPECT_THROW(extra.Finish(), config::ConfigError);
}

}  // namespace
}  // namespace tvmpc::model::test
