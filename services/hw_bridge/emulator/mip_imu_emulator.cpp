#include "services/hw_bridge/emulator/mip_imu_emulator.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "services/hw_bridge/serial_port.hpp"

namespace tvmpc::hw::emulator {

MipImuSample MipSampleFromBody(const ImuConfig& config, const Eigen::Quaterniond& q_WB,
                               const Eigen::Vector3d& omega_B, const Eigen::Vector3d& accel_B) {
  const Eigen::Matrix3d R_NED_W = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  const Eigen::Matrix3d& R_BS = config.R_body_sensor;
  Eigen::Quaterniond q_NS(R_NED_W * q_WB.toRotationMatrix() * R_BS);
  if (config.quaternion_direction == QuaternionDirection::kNedToSensor) q_NS = q_NS.conjugate();
  const Eigen::Vector3d gyro_S = R_BS.transpose() * omega_B;
  const Eigen::Vector3d accel_S = R_BS.transpose() * accel_B / config.gravity_m_s2;
  MipImuSample s;
  s.quaternion = {static_cast<float>(q_NS.w()), static_cast<float>(q_NS.x()),
                  static_cast<float>(q_NS.y()), static_cast<float>(q_NS.z())};
  for (int i = 0; i < 3; ++i) {
    s.gyro_rad_s[static_cast<size_t>(i)] = static_cast<float>(gyro_S[i]);
    s.accel_g[static_cast<size_t>(i)] = static_cast<float>(accel_S[i]);
  }
  s.has_quaternion = s.has_gyro = s.has_accel = true;
  return s;
}

PtyImuEmulator::PtyImuEmulator(const std::string& link_path, uint32_t seed)
    : link_path_(link_path), rng_(seed) {
  master_fd_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_fd_ < 0)
    throw std::runtime_error(std::string("imu emulator: posix_openpt: ") + std::strerror(errno));
  if (::grantpt(master_fd_) < 0 || ::unlockpt(master_fd_) < 0) {
    ::close(master_fd_);
    throw std::runtime_error(std::string("imu emulator: grantpt/unlockpt: ") +
                             std::strerror(errno));
  }
  const char* name = ::ptsname(master_fd_);
  if (name == nullptr) {
    ::close(master_fd_);
    throw std::runtime_error("imu emulator: ptsname failed");
  }
  slave_path_ = name;
  slave_keepalive_fd_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave_keepalive_fd_ < 0) {
    ::close(master_fd_);
    throw std::runtime_error("imu emulator: cannot open pty slave '" + slave_path_ + "'");
  }
  MakeTerminalRaw(slave_keepalive_fd_, "pty slave " + slave_path_);
  ::fcntl(master_fd_, F_SETFL, ::fcntl(master_fd_, F_GETFL) | O_NONBLOCK);
  if (!link_path_.empty()) {
    ::unlink(link_path_.c_str());
    if (::symlink(slave_path_.c_str(), link_path_.c_str()) < 0) {
      ::close(slave_keepalive_fd_);
      ::close(master_fd_);
      throw std::runtime_error("imu emulator: cannot create symlink '" + link_path_ + "' -> '" +
                               slave_path_ + "': " + std::strerror(errno));
    }
  }
}

PtyImuEmulator::~PtyImuEmulator() {
  if (!link_path_.empty()) ::unlink(link_path_.c_str());
  if (slave_keepalive_fd_ >= 0) ::close(slave_keepalive_fd_);
  if (master_fd_ >= 0) ::close(master_fd_);
}

bool PtyImuEmulator::Send(const MipImuSample& sample, int garbage_bytes) {
  uint8_t buffer[kMipMaxPacketBytes + 64];
  std::size_t n = 0;
  for (int i = 0; i < garbage_bytes && n < 64; ++i)
    buffer[n++] = static_cast<uint8_t>(rng_() & 0xFF);
  const std::size_t packet = EncodeMipImuPacket(sample, buffer + n, sizeof(buffer) - n);
  if (packet == 0) return false;
  n += packet;
  std::size_t split = n;
  if (garbage_bytes > 0) split = 1 + rng_() % (n - 1);
  std::size_t written = 0;
  while (written < n) {
    const std::size_t chunk = (written < split ? split : n) - written;
    const ssize_t w = ::write(master_fd_, buffer + written, chunk);
    if (w < 0)
      return errno == EAGAIN;  // nobody reading: drop, like a serial line without a listener
    written += static_cast<std::size_t>(w);
  }
  ++packets_sent_;
  return true;
}

}  // namespace tvmpc::hw::emulator
