#pragma once
// Commands and trunk ground truth read back from a recording (deploy/launch --record, JSON lines written by
// services/recorder), so that sim_bench can replay a real closed-loop run (e.g. a trot: feet making and
// breaking contact, gains switching between swing and stance) open-loop through SimCore.
// Bench-only helper: allocates, throws std::runtime_error naming the file on a bad recording.
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "sim_bridge/sim_core.hpp"

namespace tvmpc::sim::bench {

struct Recording {
  std::vector<LowCmdInput> commands;            // index = tick
  std::vector<bool> has_command;                // false: no low_cmd answered that tick (submit nothing)
  std::vector<Eigen::Vector3d> trunk_position;  // sim/ground_truth position per tick (NaN where missing)
};

// Reads low_cmd (first command per tick) and sim/ground_truth of ticks [0, max_ticks) from `path`.
Recording LoadRecording(const std::string& path, int max_ticks);

}  // namespace tvmpc::sim::bench
