#include "services/wbc/control_modes.hpp"

#include <array>
#include <cstddef>

namespace tvmpc::wbc_service {

const char* ModeName(ControlMode mode) {
  static constexpr std::array<const char*, kNumModes> kNames{
      "passive", "stand_up", "balance", "locomotion", "leap", "recovery_stand", "damping", "lie_down"};
  const auto i = static_cast<std::size_t>(mode);
  return i < kNames.size() ? kNames[i] : "invalid";
}

bool TransitionAllowed(ControlMode from, ControlMode to) {
  using M = ControlMode;
  if (from == to) return false;                           // nothing to do: reported as refused
  if (to == M::kDamping || to == M::kPassive) return true;  // always reachable (operator safety)
  switch (from) {
    case M::kPassive: return to == M::kStandUp || to == M::kRecoveryStand;
    case M::kStandUp: return to == M::kBalance || to == M::kLieDown;
    case M::kBalance: return to == M::kLocomotion || to == M::kLeap || to == M::kLieDown || to == M::kRecoveryStand;
    case M::kLocomotion: return to == M::kBalance || to == M::kLeap || to == M::kRecoveryStand;
    case M::kLeap: return to == M::kBalance || to == M::kLocomotion || to == M::kRecoveryStand;
    case M::kRecoveryStand: return to == M::kBalance || to == M::kLieDown;
    case M::kDamping: return false;                       // only passive (above)
    case M::kLieDown: return to == M::kStandUp;
  }
  return false;
}

}  // namespace tvmpc::wbc_service
