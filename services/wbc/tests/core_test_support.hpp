#pragma once
// Synthetic inputs for WbcCore unit tests (no simulator): the robot standing still at the stand
// pose, and plans built from it.
#include "services/wbc/wbc_core.hpp"

namespace tvmpc::wbc_service::testing {

WbcConfig TestWbcConfig();  // configs/wbc.yaml (sim_loop.cpp / core_test_support.cpp)

// Standing still: trunk at height z, level, joints at the stand pose.
WbcInputs StandingInputs(const WbcConfig& config, uint64_t tick, double z = 0.30);

// Drives a fresh core from passive through stand up to balance (synthetic standing inputs).
// Returns the next tick.
uint64_t BringToBalance(WbcCore* core, WbcOutputs* out);

}  // namespace tvmpc::wbc_service::testing
