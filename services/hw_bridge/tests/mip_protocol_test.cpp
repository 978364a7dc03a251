// MIP packets: hand-computed checksum and bytes, split packets, corruption, garbage, frame
// conversion.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "services/hw_bridge/emulator/mip_imu_emulator.hpp"
#include "services/hw_bridge/imu_device.hpp"
#include "services/hw_bridge/mip_protocol.hpp"

namespace tvmpc::hw {
namespace {

MipImuSample Sample(float k) {
  MipImuSample s;
  s.quaternion = {0.5F, 0.5F, -0.5F, 0.5F};
  s.gyro_rad_s = {0.1F * k, -0.2F, 0.3F};
  s.accel_g = {1.0F, 0.0F, -1.0F * k};
  s.has_quaternion = s.has_gyro = s.has_accel = true;
  return s;
}

std::vector<uint8_t> Encode(const MipImuSample& s) {
  std::vector<uint8_t> out(kMipMaxPacketBytes);
  out.resize(EncodeMipImuPacket(s, out.data(), out.size()));
  return out;
}

TEST(MipProtocol, ChecksumAndLayoutByHand) {
  // 75 65 80 00: a = 75, DA, 5A, 5A ; b = 75, 4F, A9, 03  (mod 256)
  const uint8_t header[4] = {0x75, 0x65, 0x80, 0x00};
  EXPECT_EQ(MipChecksum(header, 4), 0x5A03);
  const std::vector<uint8_t> p = Encode(Sample(1.0F));
  ASSERT_EQ(p.size(), 4U + 14U + 14U + 18U + 2U);
  EXPECT_EQ(p[2], 0x80);
  EXPECT_EQ(p[3], 46);
  EXPECT_EQ(p[4], 14);    // accel field length
  EXPECT_EQ(p[5], 0x04);  // scaled accel
  EXPECT_EQ(p[6], 0x3F);  // 1.0f big-endian: 3F 80 00 00
  EXPECT_EQ(p[7], 0x80);
  EXPECT_EQ(p[8], 0x00);
  EXPECT_EQ(p[18], 14);
  EXPECT_EQ(p[19], 0x05);  // scaled gyro
  EXPECT_EQ(p[32], 18);
  EXPECT_EQ(p[33], 0x0A);  // quaternion
  EXPECT_EQ(p[34], 0x3F);  // 0.5f = 3F 00 00 00
  EXPECT_EQ(p[35], 0x00);
}

TEST(MipProtocol, ValidPacketDecodes) {
  MipParser parser;
  MipImuSample out;
  const std::vector<uint8_t> p = Encode(Sample(2.0F));
  EXPECT_EQ(parser.Feed(p.data(), p.size(), &out), 1);
  EXPECT_TRUE(out.has_quaternion && out.has_gyro && out.has_accel);
  EXPECT_FLOAT_EQ(out.gyro_rad_s[0], 0.2F);
  EXPECT_FLOAT_EQ(out.accel_g[2], -2.0F);
  EXPECT_FLOAT_EQ(out.quaternion[2], -0.5F);
  EXPECT_EQ(parser.counters().packets_ok, 1U);
  EXPECT_EQ(parser.counters().bytes_discarded, 0U);
}

TEST(MipProtocol, SplitAtEveryPosition) {
  const std::vector<uint8_t> p = Encode(Sample(3.0F));
  for (std::size_t cut = 1; cut < p.size(); ++cut) {
    MipParser parser;
    MipImuSample out;
    EXPECT_EQ(parser.Feed(p.data(), cut, &out), 0) << "cut " << cut;
    EXPECT_EQ(parser.Feed(p.data() + cut, p.size() - cut, &out), 1) << "cut " << cut;
    EXPECT_FLOAT_EQ(out.accel_g[2], -3.0F);
  }
  MipParser parser;  // byte by byte
  MipImuSample out;
  int decoded = 0;
  for (uint8_t b : p) decoded += parser.Feed(&b, 1, &out);
  EXPECT_EQ(decoded, 1);
}

TEST(MipProtocol, CorruptedChecksumIsRejectedAndNextPacketDecodes) {
  std::vector<uint8_t> bad = Encode(Sample(4.0F));
  bad[10] ^= 0x01;  // inside the accel data
  const std::vector<uint8_t> good = Encode(Sample(5.0F));
  std::vector<uint8_t> stream = bad;
  stream.insert(stream.end(), good.begin(), good.end());
  MipParser parser;
  MipImuSample out;
  EXPECT_EQ(parser.Feed(stream.data(), stream.size(), &out), 1);
  EXPECT_FLOAT_EQ(out.accel_g[2], -5.0F);  // the corrupted sample (-4) was never delivered
  EXPECT_GE(parser.counters().checksum_errors, 1U);
  EXPECT_EQ(parser.counters().packets_ok, 1U);
}

TEST(MipProtocol, GarbageAndFakeSyncBetweenPackets) {
  std::mt19937 rng(3);
  std::vector<uint8_t> stream;
  int expected = 0;
  for (int k = 0; k < 30; ++k) {
    const int garbage = static_cast<int>(rng() % 20);
    for (int g = 0; g < garbage; ++g) stream.push_back(static_cast<uint8_t>(rng()));
    if (k % 5 == 0) {  // a fake header: sync bytes, a set, a length, then not enough valid bytes
      stream.insert(stream.end(), {0x75, 0x65, 0x80, 0x10, 0x01});
    }
    const std::vector<uint8_t> p = Encode(Sample(static_cast<float>(k)));
    stream.insert(stream.end(), p.begin(), p.end());
    ++expected;
  }
  MipParser parser;
  MipImuSample out;
  int decoded = 0;
  std::size_t pos = 0;
  while (pos < stream.size()) {  // random read sizes, like a serial port
    const std::size_t n = std::min<std::size_t>(1 + rng() % 40, stream.size() - pos);
    decoded += parser.Feed(stream.data() + pos, n, &out);
    pos += n;
  }
  EXPECT_EQ(decoded, expected);
  EXPECT_FLOAT_EQ(out.accel_g[2], -29.0F);
  EXPECT_GT(parser.counters().bytes_discarded, 0U);
}

TEST(MipProtocol, OtherDescriptorSetIsSkipped) {
  std::vector<uint8_t> p = {0x75, 0x65, 0x01,
                            0x02, 0x02, 0xF1};  // base command set, one empty field
  const uint16_t c = MipChecksum(p.data(), p.size());
  p.push_back(static_cast<uint8_t>(c >> 8));
  p.push_back(static_cast<uint8_t>(c));
  MipParser parser;
  MipImuSample out;
  EXPECT_EQ(parser.Feed(p.data(), p.size(), &out), 0);
  EXPECT_EQ(parser.counters().packets_other_set, 1U);
}

TEST(ImuConversion, LevelBodyGivesGravityUpAndRoundTrips) {
  ImuConfig config;  // sensor x forward, y right, z down
  MipImuSample level;
  level.quaternion = {1.0F, 0.0F, 0.0F, 0.0F};  // sensor axes aligned with NED
  level.accel_g = {0.0F, 0.0F, -1.0F};          // specific force points up = −z_sensor
  level.gyro_rad_s = {0.0F, 0.0F, 0.5F};        // yawing right (about +z down)
  level.has_quaternion = level.has_gyro = level.has_accel = true;
  const ImuMeasurement m = ConvertMipSample(config, level);
  EXPECT_TRUE(m.valid);
  EXPECT_NEAR(m.q_WB.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-6);
  EXPECT_NEAR(m.accel_B.z(), 9.80665, 1e-5);
  EXPECT_NEAR(m.omega_B.z(), -0.5, 1e-6);  // yaw right = negative yaw rate in a z-up body frame

  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const auto direction :
       {QuaternionDirection::kSensorToNed, QuaternionDirection::kNedToSensor}) {
    config.quaternion_direction = direction;
    for (int k = 0; k < 20; ++k) {
      const Eigen::Quaterniond q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
      const Eigen::Vector3d w(n(rng), n(rng), n(rng));
      const Eigen::Vector3d a(n(rng), n(rng), 9.8 + n(rng));
      const ImuMeasurement back =
          ConvertMipSample(config, emulator::MipSampleFromBody(config, q, w, a));
      EXPECT_LT(back.q_WB.angularDistance(q), 1e-5);
      EXPECT_LT((back.omega_B - w).norm(), 1e-5);
      EXPECT_LT((back.accel_B - a).norm(), 1e-4);
    }
  }
}

}  // namespace
}  // namespace tvmpc::hw
