#pragma once
// LORD MicroStrain MIP protocol (3DM-GX5 series): packet encoding and an incremental,
// resynchronising parser.
//
// Packet: 0x75 0x65 | descriptor set (1 byte) | payload length (1 byte) | fields | checksum (2
// bytes). Field:  length (1 byte, counts itself, the descriptor byte and the data) | field
// descriptor | data. Checksum: 8-bit Fletcher over every byte from the first sync byte to the last
// payload byte,
//   a += byte; b += a (mod 256); sent as a then b.
// Multi-byte values are big-endian; floats are IEEE-754 single precision.
//
// Fields used here, all in the IMU (sensor) data descriptor set 0x80:
//   0x04 scaled accelerometer  float x, y, z  [g]      (specific force in the sensor frame)
//   0x05 scaled gyroscope      float x, y, z  [rad/s]  (sensor frame)
//   0x0A orientation quaternion float q0, q1, q2, q3 (q0 scalar) — the sensor attitude w.r.t. the
//        local NED frame; the direction of the rotation is a config choice (see imu_device.hpp).
// Other fields in a 0x80 packet are skipped; packets of other descriptor sets are counted and
// skipped.
#include <array>
#include <cstddef>
#include <cstdint>

namespace tvmpc::hw {

constexpr uint8_t kMipSync1 = 0x75;
constexpr uint8_t kMipSync2 = 0x65;
constexpr uint8_t kMipImuDataSet = 0x80;
constexpr uint8_t kMipFieldScaledAccel = 0x04;
constexpr uint8_t kMipFieldScaledGyro = 0x05;
constexpr uint8_t kMipFieldQuaternion = 0x0A;
constexpr std::size_t kMipMaxPacketBytes = 4 + 255 + 2;

// One decoded 0x80 packet, sensor frame and sensor units.
struct MipImuSample {
  std::array<float, 4> quaternion{1.0F, 0.0F, 0.0F, 0.0F};  // q0 (scalar), q1, q2, q3
  std::array<float, 3> gyro_rad_s{};
  std::array<float, 3> accel_g{};
  bool has_quaternion = false;
  bool has_gyro = false;
  bool has_accel = false;
};

// Fletcher checksum of `n` bytes, returned as (a << 8) | b.
uint16_t MipChecksum(const uint8_t* bytes, std::size_t n);

// Encode `sample` (the fields it has) as one 0x80 packet into `out`; returns the packet length.
std::size_t EncodeMipImuPacket(const MipImuSample& sample, uint8_t* out, std::size_t capacity);

struct MipParserCounters {
  uint64_t packets_ok = 0;         // valid 0x80 packets decoded
  uint64_t packets_other_set = 0;  // valid packets of other descriptor sets (ignored)
  uint64_t checksum_errors = 0;
  uint64_t malformed_fields = 0;  // valid checksum but a field length that does not fit
  uint64_t bytes_discarded = 0;   // garbage skipped while searching for the sync bytes
};

// Byte-stream parser: feed it whatever read() returned (any split); never allocates or throws.
class MipParser {
 public:
  // Consume `n` bytes. Each complete valid 0x80 packet overwrites *latest; returns how many did.
  int Feed(const uint8_t* bytes, std::size_t n, MipImuSample* latest);
  const MipParserCounters& counters() const { return counters_; }

 private:
  // Try to decode packets from buffer_; returns number of IMU packets decoded.
  int Drain(MipImuSample* latest);
  void Discard(std::size_t n);

  std::array<uint8_t, 2 * kMipMaxPacketBytes> buffer_{};
  std::size_t size_ = 0;
  MipParserCounters counters_;
};

}  // namespace tvmpc::hw
