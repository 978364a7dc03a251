#pragma once
// Pure translation between the simulator core's plain structs and the DDS message types
// (idl/low_level.idl, ground_truth.idl). No I/O; allocation-free; never throws.
#include <cstdint>

#include "common/dds/messages.hpp"
#include "sim_bridge/sim_core.hpp"

namespace tvmpc::sim {

// Copies the 12 motor commands and the tick. The checksum is checked separately (msg::VerifyChecksum).
void FromMsg(const msg::LowCmd& in, LowCmdInput* out);

// stamp_ns: the sample's time [ns] (simulation time in the simulator); tick: the published tick.
void ToMsg(const LowStateOutput& in, uint64_t tick, uint64_t stamp_ns, uint32_t status_flags,
           msg::LowState* out);
void ToMsg(const GroundTruthOutput& in, uint64_t tick, uint64_t stamp_ns, msg::GroundTruth* out);

}  // namespace tvmpc::sim
