#pragma once
// DDS message <-> bridge core translation (pure functions; the only hw_bridge code besides main.cpp
// that sees the generated message types).
#include "common/dds/messages.hpp"
#include "services/hw_bridge/hw_bridge_core.hpp"
#include "services/hw_bridge/low_command.hpp"

namespace tvmpc::hw {

// Copies every field; checksum_ok = msg::VerifyChecksum(cmd).
LowCommand FromMsg(const msg::LowCmd& cmd);

// Fills every LowState_ field: motors from the joints, IMU (body frame = the published IMU frame),
// status bits kLowStateCmdTimeout, kLowStateCmdBadChecksum, kLowStateEstop, kLowStateImuFault,
// kLowStateMotorFault (never kLowStateSimulated/kLowStateLockstep/kLowStatePaused).
void ToMsg(const BridgeLowState& state, msg::LowState* out);

// The operator's explicit (re-)enable: an Estop_ sample with engaged = 0 and reason exactly
// "enable". Any other sample with engaged = 0 only releases the stop (the motors stay damped until
// enabled).
inline constexpr const char* kEstopEnableReason = "enable";
bool IsEnableRequest(const msg::Estop& estop);

}  // namespace tvmpc::hw
