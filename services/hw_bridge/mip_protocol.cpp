#include "services/hw_bridge/mip_protocol.hpp"

#include <cstring>

namespace tvmpc::hw {

uint16_t MipChecksum(const uint8_t* bytes, std::size_t n) {
  uint8_t a = 0;
  uint8_t b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    a = static_cast<uint8_t>(a + bytes[i]);
    b = static_cast<uint8_t>(b + a);
  }
  return static_cast<uint16_t>((a << 8) | b);
}

namespace {

void PutFloatBe(float value, uint8_t* out) {
  uint32_t bits = 0;
  std::memcpy(&bits, &value, 4);
  out[0] = static_cast<uint8_t>(bits >> 24);
  out[1] = static_cast<uint8_t>(bits >> 16);
  out[2] = static_cast<uint8_t>(bits >> 8);
  out[3] = static_cast<uint8_t>(bits);
}

float GetFloatBe(const uint8_t* in) {
  const uint32_t bits = (static_cast<uint32_t>(in[0]) << 24) |
                        (static_cast<uint32_t>(in[1]) << 16) | (static_cast<uint32_t>(in[2]) << 8) |
                        static_cast<uint32_t>(in[3]);
  float value = 0.0F;
  std::memcpy(&value, &bits, 4);
  return value;
}

// Append a field of `count` floats; returns the new write position.
std::size_t PutField(uint8_t descriptor, const float* values, std::size_t count, uint8_t* out,
                     std::size_t pos) {
  out[pos] = static_cast<uint8_t>(2 + 4 * count);
  out[pos + 1] = descriptor;
  for (std::size_t i = 0; i < count; ++i) PutFloatBe(values[i], out + pos + 2 + 4 * i);
  return pos + 2 + 4 * count;
}

}  // namespace

std::size_t EncodeMipImuPacket(const MipImuSample& sample, uint8_t* out, std::size_t capacity) {
  const std::size_t payload =
      (sample.has_accel ? 14 : 0) + (sample.has_gyro ? 14 : 0) + (sample.has_quaternion ? 18 : 0);
  const std::size_t total = 4 + payload + 2;
  if (capacity < total) return 0;
  out[0] = kMipSync1;
  out[1] = kMipSync2;
  out[2] = kMipImuDataSet;
  out[3] = static_cast<uint8_t>(payload);
  std::size_t pos = 4;
  if (sample.has_accel) pos = PutField(kMipFieldScaledAccel, sample.accel_g.data(), 3, out, pos);
  if (sample.has_gyro) pos = PutField(kMipFieldScaledGyro, sample.gyro_rad_s.data(), 3, out, pos);
  if (sample.has_quaternion)
    pos = PutField(kMipFieldQuaternion, sample.quaternion.data(), 4, out, pos);
  const uint16_t checksum = MipChecksum(out, pos);
  out[pos] = static_cast<uint8_t>(checksum >> 8);
  out[pos + 1] = static_cast<uint8_t>(checksum);
  return total;
}

int MipParser::Feed(const uint8_t* bytes, std::size_t n, MipImuSample* latest) {
  int decoded = 0;
  while (n > 0) {
    const std::size_t room = buffer_.size() - size_;
    const std::size_t take = n < room ? n : room;
    std::memcpy(buffer_.data() + size_, bytes, take);
    size_ += take;
    bytes += take;
    n -= take;
    decoded += Drain(latest);
  }
  return decoded;
}

void MipParser::Discard(std::size_t n) {
  std::memmove(buffer_.data(), buffer_.data() + n, size_ - n);
  size_ -= n;
}

int MipParser::Drain(MipImuSample* latest) {
  int decoded = 0;
  while (true) {
    // Find the sync pair; keep a trailing 0x75 that may be the first half of one.
    std::size_t start = 0;
    while (start + 1 < size_ && !(buffer_[start] == kMipSync1 && buffer_[start + 1] == kMipSync2))
      ++start;
    if (start + 1 >= size_ && size_ > 0 && buffer_[size_ - 1] != kMipSync1) start = size_;
    if (start > 0) {
      if (start > size_) start = size_;
      counters_.bytes_discarded += start;
      Discard(start);
    }
    if (size_ < 4) return decoded;
    const std::size_t total = 4 + static_cast<std::size_t>(buffer_[3]) + 2;
    if (size_ < total) return decoded;
    const uint16_t expected = MipChecksum(buffer_.data(), total - 2);
    const uint16_t received = static_cast<uint16_t>((buffer_[total - 2] << 8) | buffer_[total - 1]);
    if (expected != received) {
      // Not a packet (or a corrupted one): skip this sync byte and search again from the next byte.
      ++counters_.checksum_errors;
      counters_.bytes_discarded += 1;
      Discard(1);
      continue;
    }
    if (buffer_[2] != kMipImuDataSet) {
      ++counters_.packets_other_set;
      Discard(total);
      continue;
    }
    MipImuSample sample;
    bool malformed = false;
    std::size_t pos = 4;
    while (pos < total - 2) {
      const std::size_t len = buffer_[pos];
      if (len < 2 || pos + len > total - 2) {
        malformed = true;
        break;
      }
      const uint8_t descriptor = buffer_[pos + 1];
      const uint8_t* data = buffer_.data() + pos + 2;
      if (descriptor == kMipFieldScaledAccel && len == 14) {
        for (int i = 0; i < 3; ++i)
          sample.accel_g[static_cast<size_t>(i)] = GetFloatBe(data + 4 * i);
        sample.has_accel = true;
      } else if (descriptor == kMipFieldScaledGyro && len == 14) {
        for (int i = 0; i < 3; ++i)
          sample.gyro_rad_s[static_cast<size_t>(i)] = GetFloatBe(data + 4 * i);
        sample.has_gyro = true;
      } else if (descriptor == kMipFieldQuaternion && len == 18) {
        for (int i = 0; i < 4; ++i)
          sample.quaternion[static_cast<size_t>(i)] = GetFloatBe(data + 4 * i);
        sample.has_quaternion = true;
      }
      pos += len;
    }
    Discard(total);
    if (malformed) {
      ++counters_.malformed_fields;
      continue;
    }
    ++counters_.packets_ok;
    ++decoded;
    *latest = sample;
  }
}

}  // namespace tvmpc::hw
