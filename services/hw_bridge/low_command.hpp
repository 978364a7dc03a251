#pragma once
// Plain (DDS-free) copy of one LowCmd_ sample as the bridge core sees it. msg_translation.hpp fills
// it from the DDS message and verifies the message checksum there.
#include <array>
#include <cstdint>

#include "services/hw_bridge/joint_types.hpp"

namespace tvmpc::hw {

enum class MotorCommandMode : uint8_t { kDamping = 0, kPd = 1 };

struct MotorCommand {
  uint8_t mode = 0;  // MotorCommandMode as sent; other values are invalid and reject the command
  double q = 0.0;    // [rad]
  double dq = 0.0;   // [rad/s]
  double kp = 0.0;   // [N·m/rad]
  double kd = 0.0;   // [N·m·s/rad]
  double tau = 0.0;  // [N·m]
};

struct LowCommand {
  uint64_t tick = 0;      // the low_state tick the command answers
  uint64_t stamp_ns = 0;  // sender's time [ns]
  std::array<MotorCommand, kNumJoints> motors{};
  bool checksum_ok = false;  // the LowCmd_ checksum matched its payload
};

}  // namespace tvmpc::hw
