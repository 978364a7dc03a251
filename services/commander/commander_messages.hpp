#pragma once
// Translation between the commander's plain structs and the DDS messages. Pure functions; never
// throw or allocate (except the std::string fields of DiagnosticsSample).
#include <cstdint>

#include "common/dds/messages.hpp"
#include "services/commander/run_metrics.hpp"
#include "services/commander/scenario.hpp"
#include "services/commander/timeline.hpp"

namespace tvmpc::commander {

void ToMsg(const HighCommand& cmd, uint64_t stamp_ns, msg::HighCmd* out);
void ToMsg(const TerrainSpec& terrain, uint64_t stamp_ns, msg::Terrain* out);

// Trunk state from the simulator's ground truth (time = sim_time_s) ...
MotionSample FromGroundTruth(const msg::GroundTruth& m);
// ... or from the estimator (time = stamp_ns, the bridge's clock).
MotionSample FromBodyState(const msg::BodyState& m);

PlanStatsSample FromPlan(const msg::MpcPlan& m);
DiagnosticsSample FromDiagnostics(const msg::Diagnostics& m);

}  // namespace tvmpc::commander
