#pragma once
// Pure translation between the DDS messages (common/dds/messages.hpp) and WbcCore's plain
// structs. Never allocates or throws. Layouts: docs/wbc.md and idl/*.idl.
#include "common/dds/messages.hpp"
#include "services/wbc/wbc_core.hpp"

namespace tvmpc::wbc_service {

void FromMsg(const msg::LowState& m, JointStateInput* out);
void FromMsg(const msg::BodyState& m, BodyStateInput* out);
// An all-zero plane rotation (a planner that does not fill it) becomes the identity (flat).
void FromMsg(const msg::MpcPlan& m, PlanData* out);
// An out-of-range mode value is kept as is: WbcCore refuses it as "unknown mode".
void FromMsg(const msg::HighCmd& m, HighCommandInput* out);
// Fills tick, stamp, motors and the checksum (msg::SetChecksum).
void ToMsg(const WbcOutputs& out, uint64_t stamp_ns, msg::LowCmd* m);

}  // namespace tvmpc::wbc_service
