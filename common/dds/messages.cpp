#include "common/dds/messages.hpp"

#include <cstring>

namespace tvmpc::msg {
namespace {

uint32_t FoldWords(uint64_t bits) {
  return static_cast<uint32_t>(bits) ^ static_cast<uint32_t>(bits >> 32);
}

uint32_t FoldDouble(double value) {
  uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  return FoldWords(bits);
}

}  // namespace

uint32_t ComputeChecksum(const LowCmd& cmd) {
  uint32_t sum = FoldWords(cmd.tick) ^ FoldWords(cmd.stamp_ns);
  for (const MotorCmd& m : cmd.motors) {
    sum ^= static_cast<uint32_t>(m.mode);
    sum ^= FoldDouble(m.q) ^ FoldDouble(m.dq) ^ FoldDouble(m.kp) ^ FoldDouble(m.kd) ^
           FoldDouble(m.tau);
  }
  return sum;
}

void SetChecksum(LowCmd* cmd) { cmd->checksum = ComputeChecksum(*cmd); }

bool VerifyChecksum(const LowCmd& cmd) { return cmd.checksum == ComputeChecksum(cmd); }

}  // namespace tvmpc::msg
