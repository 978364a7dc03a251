#include "common/model/model_config.hpp"

#include <cmath>
#include <filesystem>

namespace tvmpc::model {

RobotModelConfig ReadRobotModelConfig(const config::Node& section) {
  RobotModelConfig c;
  const std::filesystem::path urdf(section.Get<std::string>("urdf_file"));
  c.urdf_file = urdf.is_absolute() ? urdf.string()
                                   : (std::filesystem::path(section.file()).parent_path() / urdf)
                                         .lexically_normal()
                                         .string();
  c.rotor_armature = section.GetEnum<RotorArmature>(
      "rotor_armature",
      {{"none", RotorArmature::kNone}, {"mini_cheetah", RotorArmature::kMiniCheetah}});
  c.gravity_m_s2 = section.GetOr<double>("gravity_m_s2", 9.81);
  section.Check(std::isfinite(c.gravity_m_s2) && c.gravity_m_s2 >= 0.0, "gravity_m_s2",
                "a non-negative number [m/s^2]");
  return c;
}

RobotModelOptions ToOptions(const RobotModelConfig& config) {
  RobotModelOptions options;
  if (config.rotor_armature == RotorArmature::kMiniCheetah) {
    options.joint_armature_kgm2 = kMiniCheetahRotorArmatureKgm2;
  }
  options.gravity_W = Eigen::Vector3d(0.0, 0.0, -config.gravity_m_s2);
  return options;
}

RobotModel LoadRobotModel(const RobotModelConfig& config) {
  return LoadRobotModel(config.urdf_file, ToOptions(config));
}

}  // namespace tvmpc::model
