#pragma once
// SPIne wire frames: the byte-exact command and data frames exchanged with one SPIne board (two
// legs) per control tick. Values here are in BOARD units (after the robot <-> board conventions of
// joint_conventions.hpp).
//
// Layout (32-bit words, little-endian floats/ints on the host, then the two bytes of every 16-bit
// word swapped on the wire — the SPIne firmware reads 16-bit words MSB first):
//   command, 33 words = 132 bytes: q_des_abad[2] q_des_hip[2] q_des_knee[2] qd_des_abad[2]
//   qd_des_hip[2]
//     qd_des_knee[2] kp_abad[2] kp_hip[2] kp_knee[2] kd_abad[2] kd_hip[2] kd_knee[2] tau_abad_ff[2]
//     tau_hip_ff[2] tau_knee_ff[2] (floats) flags[2] (int32) checksum (int32)
//   data, 15 words = 60 bytes: q_abad[2] q_hip[2] q_knee[2] qd_abad[2] qd_hip[2] qd_knee[2]
//   (floats)
//     flags[2] (int32) checksum (int32)
// Index [0]/[1] is the first/second leg of the board. Checksum = XOR of the 32 (resp. 14) preceding
// words as uint32 in host order (computed before the byte swap).
#include <array>
#include <cstddef>
#include <cstdint>

namespace tvmpc::hw {

constexpr std::size_t kSpineCommandWords = 33;
constexpr std::size_t kSpineDataWords = 15;
constexpr std::size_t kSpineCommandBytes = kSpineCommandWords * 4;  // 132
constexpr std::size_t kSpineDataBytes = kSpineDataWords * 4;        // 60
// Every SPI transfer is full duplex and kSpineCommandBytes long both ways; the board's data frame
// occupies the first kSpineDataBytes of the received bytes, the rest is padding (ignored).
constexpr std::size_t kSpineTransferBytes = kSpineCommandBytes;

// Bit 0 of a leg's flags word: motors of that leg enabled (board runs its PD); 0 = motors off (no
// torque).
constexpr int32_t kSpineFlagEnable = 0x1;

// Command for the two legs of one board, board units (rad, rad/s, N·m/rad, N·m·s/rad, N·m).
struct SpineCommand {
  float q_des_abad[2], q_des_hip[2], q_des_knee[2];
  float qd_des_abad[2], qd_des_hip[2], qd_des_knee[2];
  float kp_abad[2], kp_hip[2], kp_knee[2];
  float kd_abad[2], kd_hip[2], kd_knee[2];
  float tau_abad_ff[2], tau_hip_ff[2], tau_knee_ff[2];
  int32_t flags[2];
  int32_t checksum;  // filled by PackSpineCommand
};
static_assert(sizeof(SpineCommand) == kSpineCommandBytes,
              "SpineCommand must be 33 packed 32-bit words");

// Measured joint state of the two legs of one board, board units.
struct SpineData {
  float q_abad[2], q_hip[2], q_knee[2];
  float qd_abad[2], qd_hip[2], qd_knee[2];
  int32_t flags[2];
  int32_t checksum;  // filled by PackSpineData
};
static_assert(sizeof(SpineData) == kSpineDataBytes, "SpineData must be 15 packed 32-bit words");

using SpineCommandBytes = std::array<uint8_t, kSpineCommandBytes>;
using SpineTransferBytes = std::array<uint8_t, kSpineTransferBytes>;

// XOR of the first `n_words` 32-bit words of `words`.
uint32_t XorChecksum(const uint32_t* words, std::size_t n_words);

// Swap the two bytes of every 16-bit word of `bytes` (n must be even); its own inverse.
void SwapBytePairs(uint8_t* bytes, std::size_t n);

// Struct -> wire bytes; the checksum field of the output is computed here (the input's checksum is
// ignored).
void PackSpineCommand(const SpineCommand& command, uint8_t out[kSpineCommandBytes]);
void PackSpineData(const SpineData& data, uint8_t out[kSpineDataBytes]);

// Wire bytes -> struct. Returns false (and still fills `out`) if the checksum does not match.
bool UnpackSpineCommand(const uint8_t in[kSpineCommandBytes], SpineCommand* out);
bool UnpackSpineData(const uint8_t in[kSpineDataBytes], SpineData* out);

}  // namespace tvmpc::hw
