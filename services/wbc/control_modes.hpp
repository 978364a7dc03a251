#pragma once
// Control modes of the WBC service and the table of allowed transitions (docs/wbc.md).
// Values equal tvmpc::msg::Mode (checked in msg_translation.cpp); no DDS types here.
#include <cstdint>

namespace tvmpc::wbc_service {

enum class ControlMode : uint8_t {
  kPassive = 0,    // zero torque (PD with zero gains)
  kStandUp,        // joint interpolation from the current joints to the stand pose, then hold
  kBalance,        // WBC, all four feet in stance, trunk pose from HighCmd_ (plan forces if any)
  kLocomotion,     // WBC following the MpcPlan_ (contacts, forces, references, footholds)
  kLeap,           // as locomotion, without the orientation limit (flips are planned)
  kRecoveryStand,  // fold the legs, then stand up, then balance
  kDamping,        // motor damping only; latched until a passive request
  kLieDown,        // joint interpolation to the folded pose, then hold
};
inline constexpr int kNumModes = 8;

const char* ModeName(ControlMode mode);

// True if `to` may be requested while in `from` (the edge exists in the table). Guards that
// depend on the state (stand-up finished, a plan present) are checked by WbcCore.
bool TransitionAllowed(ControlMode from, ControlMode to);

}  // namespace tvmpc::wbc_service
