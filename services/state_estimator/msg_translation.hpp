#pragma once
// Pure translation between DDS messages and the estimator core's structs (unit-tested).
#include "common/dds/messages.hpp"
#include "services/state_estimator/estimator_core.hpp"

namespace tvmpc::estimator {

// Joint and IMU fields of a LowState_ into the core's inputs (plan fields untouched).
void FromMsg(const msg::LowState& low_state, EstimatorInputs* in);
// The gait timing of a plan, valid at plan.tick.
void TimingFromPlan(const msg::MpcPlan& plan, estimation::GaitTiming* timing);
void ToMsg(const BodyEstimate& estimate, msg::BodyState* out);

}  // namespace tvmpc::estimator
