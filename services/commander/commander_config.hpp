#pragma once
// configs/commander.yaml: where the commander takes its clock and trunk state from, progress
// and command pacing, and the interactive (teleop) settings. docs/usage.md lists every key.
#include <string>
#include <vector>

#include "services/commander/commander_core.hpp"
#include "services/commander/teleop.hpp"

namespace tvmpc::commander {

enum class MotionSource {
  kGroundTruth,  // rt/<robot>/sim/ground_truth (simulator; time = sim_time_s)
  kBodyState,    // rt/<robot>/body_state (hardware; time = the bridge's stamp)
};

struct CommanderConfig {
  MotionSource motion_source = MotionSource::kGroundTruth;
  CommanderSettings settings;
  TeleopSettings teleop;
};

CommanderConfig LoadCommanderConfig(const config::Node& root);  // calls Finish()
CommanderConfig LoadCommanderConfigFile(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace tvmpc::commander
