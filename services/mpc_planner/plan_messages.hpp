#pragma once
// Translation between the DDS messages of the planner service and the core's plain structs (pure functions, no
// allocation, no throw). Invalid or out-of-range message content becomes an input marked invalid, never an
// exception: a BodyState_ whose status is not ok → BodyInput.valid = false; a Terrain_ with a bad plane count,
// plane index or zero normal → TerrainInput.valid = false; an unknown HighCmd_ mode → kIdle, unknown gait → stand.
#include "common/dds/messages.hpp"
#include "services/mpc_planner/planner_core.hpp"

namespace tvmpc::planner {

BodyInput FromMsg(const msg::BodyState& m);
CommandInput FromMsg(const msg::HighCmd& m);
// Commands are read newest-first, but a leap trigger is a one-shot pulse: folding the samples of a batch oldest
// first, a newer leap-mode sample without the trigger keeps a trigger (with its sequence and leap parameters)
// that is still pending, so that a re-send arriving before the next plan tick cannot erase it. The planner takes
// a trigger once per sequence, so the kept one is not taken twice.
void FoldCommand(const CommandInput& sample, CommandInput* current);
TerrainInput FromMsg(const msg::Terrain& m, double default_mu);

// Fills every field of the MpcPlan_ (entries beyond the horizon are zero). Durations that never end are −1.
void ToMsg(const Plan& plan, msg::MpcPlan* out);

}  // namespace tvmpc::planner
