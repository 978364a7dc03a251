#pragma once
// Helpers shared by the simulator tests: the project's config files and scripted commands.
#include <string>

#include "sim_bridge/sim_core.hpp"

namespace tvmpc::sim::testing {

std::string SourcePath(const std::string& relative);
// configs/sim_bridge.yaml with noise switched off (tests add noise where they test it).
SimConfig TestConfig();
// All twelve joints in PD mode holding the per-leg angles leg_q with gains kp, kd.
LowCmdInput HoldCommand(const Eigen::Vector3d& leg_q, double kp, double kd);

}  // namespace tvmpc::sim::testing
