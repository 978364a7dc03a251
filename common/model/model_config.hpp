#pragma once
// The `robot_model:` section that services embed in their YAML config, so that every consumer
// of the rigid-body model names the URDF and the model options the same way:
//
//   robot_model:
//     urdf_file: robot/mini_cheetah.urdf   # relative to the YAML file's folder, or absolute
//     rotor_armature: none                 # none | mini_cheetah (kMiniCheetahRotorArmatureKgm2)
//     gravity_m_s2: 9.81                   # optional, default 9.81 (world -z)
//
// Setup-time only: throws config::ConfigError naming file and key.

#include <string>

#include "common/config/yaml_config.hpp"
#include "common/model/robot_model.hpp"

namespace tvmpc::model {

enum class RotorArmature { kNone, kMiniCheetah };

struct RobotModelConfig {
  std::string urdf_file;  // resolved path
  RotorArmature rotor_armature = RotorArmature::kNone;
  double gravity_m_s2 = 9.81;
};

// Reads the keys of `section` (e.g. root.Child("robot_model")). The caller's root Finish()
// reports unknown keys in it.
RobotModelConfig ReadRobotModelConfig(const config::Node& section);

RobotModelOptions ToOptions(const RobotModelConfig& config);

// LoadRobotModel(config.urdf_file, ToOptions(config)).
RobotModel LoadRobotModel(const RobotModelConfig& config);

}  // namespace tvmpc::model
