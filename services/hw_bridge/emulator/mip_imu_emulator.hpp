#pragma once
// EMULATED 3DM-GX5 IMU: real MIP 0x80 packets (accel, gyro, quaternion) written to the master side
// of a pseudo-terminal; the bridge opens the slave side exactly as it opens the real /dev/ttyACM0
// (the config's imu.device path is a symlink to the pty slave made by the emulator).
#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "services/hw_bridge/imu_device.hpp"
#include "services/hw_bridge/mip_protocol.hpp"

namespace tvmpc::hw::emulator {

// Inverse of ConvertMipSample: the sensor sample an IMU mounted per `config` would report for a
// body with orientation q_WB, angular velocity omega_B [rad/s] and specific force accel_B [m/s²].
MipImuSample MipSampleFromBody(const ImuConfig& config, const Eigen::Quaterniond& q_WB,
                               const Eigen::Vector3d& omega_B, const Eigen::Vector3d& accel_B);

class PtyImuEmulator {
 public:
  // Opens a pty and (if link_path is not empty) makes link_path a symlink to its slave, replacing a
  // stale link. Throws std::runtime_error naming the step. `seed` drives the optional garbage
  // bytes.
  PtyImuEmulator(const std::string& link_path, uint32_t seed);
  ~PtyImuEmulator();
  PtyImuEmulator(const PtyImuEmulator&) = delete;
  PtyImuEmulator& operator=(const PtyImuEmulator&) = delete;

  // Write one packet; with `garbage_bytes` > 0 that many random bytes precede it, and the packet is
  // written in two separate write() calls split at a random point (exercises resync and split
  // reads). A full pty buffer (nobody reading) drops the packet. Returns false if the write failed.
  bool Send(const MipImuSample& sample, int garbage_bytes);

  const std::string& slave_path() const { return slave_path_; }
  uint64_t packets_sent() const { return packets_sent_; }

 private:
  int master_fd_ = -1;
  int slave_keepalive_fd_ = -1;  // keeps the pty alive while the bridge reconnects
  std::string slave_path_;
  std::string link_path_;
  std::mt19937 rng_;
  uint64_t packets_sent_ = 0;
};

}  // namespace tvmpc::hw::emulator
