// SPIne frame packing vs hand-computed words and bytes.
#include <gtest/gtest.h>

#include <cstring>

#include "services/hw_bridge/spine_frames.hpp"

namespace tvmpc::hw {
namespace {

// Host-order word i of a wire frame (undo the 16-bit byte swap by hand, independently of
// SwapBytePairs).
uint32_t WireWord(const uint8_t* bytes, int i) {
  const uint8_t* w = bytes + 4 * i;
  // wire = [b1 b0 b3 b2] of little-endian host bytes [b0 b1 b2 b3]
  return static_cast<uint32_t>(w[1]) | (static_cast<uint32_t>(w[0]) << 8) |
         (static_cast<uint32_t>(w[3]) << 16) | (static_cast<uint32_t>(w[2]) << 24);
}

TEST(SpineFrames, CommandMatchesHandComputedWords) {
  SpineCommand c{};
  c.q_des_abad[0] = 1.0F;   // word 0  = 0x3F800000
  c.q_des_abad[1] = -2.0F;  // word 1  = 0xC0000000
  c.tau_knee_ff[1] = 0.5F;  // word 29 = 0x3F000000
  c.flags[0] = 1;           // word 30 = 0x00000001
  c.checksum = 12345;       // ignored: recomputed
  uint8_t bytes[kSpineCommandBytes];
  PackSpineCommand(c, bytes);
  // word 0 host bytes 00 00 80 3F, swapped on the wire: 00 00 3F 80
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0x00);
  EXPECT_EQ(bytes[2], 0x3F);
  EXPECT_EQ(bytes[3], 0x80);
  // word 30 (flags[0] = 1): host 01 00 00 00 -> wire 00 01 00 00
  EXPECT_EQ(bytes[120], 0x00);
  EXPECT_EQ(bytes[121], 0x01);
  EXPECT_EQ(bytes[122], 0x00);
  EXPECT_EQ(bytes[123], 0x00);
  // checksum by hand: 0x3F800000 ^ 0xC0000000 ^ 0x3F000000 ^ 0x00000001 = 0xC0800001
  EXPECT_EQ(WireWord(bytes, 32), 0xC0800001U);
  EXPECT_EQ(WireWord(bytes, 29), 0x3F000000U);
  EXPECT_EQ(WireWord(bytes, 1), 0xC0000000U);

  SpineCommand back{};
  ASSERT_TRUE(UnpackSpineCommand(bytes, &back));
  EXPECT_EQ(back.q_des_abad[0], 1.0F);
  EXPECT_EQ(back.q_des_abad[1], -2.0F);
  EXPECT_EQ(back.tau_knee_ff[1], 0.5F);
  EXPECT_EQ(back.flags[0], 1);
  EXPECT_EQ(static_cast<uint32_t>(back.checksum), 0xC0800001U);
}

TEST(SpineFrames, DataMatchesHandComputedWordsAndDetectsCorruption) {
  SpineData d{};
  d.q_abad[0] = 1.0F;    // word 0  = 0x3F800000
  d.qd_knee[1] = 0.25F;  // word 11 = 0x3E800000
  d.flags[1] = 0x10000;  // word 13 = 0x00010000
  uint8_t bytes[kSpineDataBytes];
  PackSpineData(d, bytes);
  // 0x3F800000 ^ 0x3E800000 ^ 0x00010000 = 0x01010000
  EXPECT_EQ(WireWord(bytes, 14), 0x01010000U);
  EXPECT_EQ(WireWord(bytes, 11), 0x3E800000U);
  SpineData back{};
  ASSERT_TRUE(UnpackSpineData(bytes, &back));
  EXPECT_EQ(back.qd_knee[1], 0.25F);
  EXPECT_EQ(back.flags[1], 0x10000);
  for (std::size_t i = 0; i < kSpineDataBytes; ++i) {
    uint8_t corrupted[kSpineDataBytes];
    std::memcpy(corrupted, bytes, sizeof(bytes));
    corrupted[i] ^= 0x04;
    EXPECT_FALSE(UnpackSpineData(corrupted, &back))
        << "flipped bit in byte " << i << " not detected";
  }
}

TEST(SpineFrames, ByteSwapIsOwnInverseAndSwapsPairs) {
  uint8_t b[6] = {1, 2, 3, 4, 5, 6};
  SwapBytePairs(b, 6);
  EXPECT_EQ(b[0], 2);
  EXPECT_EQ(b[1], 1);
  EXPECT_EQ(b[4], 6);
  SwapBytePairs(b, 6);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(b[i], i + 1);
  const uint32_t words[3] = {0xF0F0F0F0U, 0x0F0F0F0FU, 0x00000001U};
  EXPECT_EQ(XorChecksum(words, 3), 0xFFFFFFFEU);
}

}  // namespace
}  // namespace tvmpc::hw
