#include "services/hw_bridge/imu_device.hpp"

#include <unistd.h>

#include <cerrno>

#include "services/hw_bridge/serial_port.hpp"

namespace tvmpc::hw {

ImuMeasurement ConvertMipSample(const ImuConfig& config, const MipImuSample& s) {
  ImuMeasurement m;
  const Eigen::Matrix3d R_W_NED = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  Eigen::Quaterniond q(s.quaternion[0], s.quaternion[1], s.quaternion[2], s.quaternion[3]);
  const double norm = q.norm();
  if (norm > 1e-6) q.coeffs() /= norm;
  if (config.quaternion_direction == QuaternionDirection::kNedToSensor) q = q.conjugate();
  const Eigen::Matrix3d R_WB = R_W_NED * q.toRotationMatrix() * config.R_body_sensor.transpose();
  m.q_WB = Eigen::Quaterniond(R_WB);
  if (m.q_WB.w() < 0.0) m.q_WB.coeffs() *= -1.0;
  m.omega_B =
      config.R_body_sensor * Eigen::Vector3d(s.gyro_rad_s[0], s.gyro_rad_s[1], s.gyro_rad_s[2]);
  m.accel_B = config.R_body_sensor * Eigen::Vector3d(s.accel_g[0], s.accel_g[1], s.accel_g[2]) *
              config.gravity_m_s2;
  m.valid = s.has_quaternion && s.has_gyro && s.has_accel && norm > 1e-6;
  return m;
}

MicrostrainImu::MicrostrainImu(const ImuConfig& config) : config_(config) {}

MicrostrainImu::~MicrostrainImu() {
  if (fd_ >= 0) ::close(fd_);
}

void MicrostrainImu::OnConfigure() { fd_ = OpenRawSerialPort(config_.device, config_.baud); }

void MicrostrainImu::OnActivate() {
  last_sample_s_ = -1.0;
  activated_s_ = -1.0;
}

void MicrostrainImu::OnDeactivate() noexcept {}

DeviceStatus MicrostrainImu::Read(double now_s, ImuMeasurement* out) {
  if (state() != LifecycleState::kActive) return DeviceStatus::kNotActive;
  if (activated_s_ < 0.0) activated_s_ = now_s;
  uint8_t buffer[512];
  int fresh = 0;
  bool read_error = false;
  // Bounded drain: at 921600 baud at most ~92 bytes arrive per ms, so a few reads empty the port.
  for (int i = 0; i < 16; ++i) {
    const ssize_t n = ::read(fd_, buffer, sizeof(buffer));
    if (n > 0) {
      fresh += parser_.Feed(buffer, static_cast<std::size_t>(n), &sample_);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) read_error = true;
    break;
  }
  if (fresh > 0) {
    const ImuMeasurement converted = ConvertMipSample(config_, sample_);
    if (converted.valid) {
      latest_ = converted;
      last_sample_s_ = now_s;
    }
  }
  *out = latest_;
  const double since = now_s - (last_sample_s_ >= 0.0 ? last_sample_s_ : activated_s_);
  if (since > config_.timeout_s) {
    out->valid = false;
    return DeviceStatus::kStale;
  }
  if (read_error) return DeviceStatus::kError;
  if (last_sample_s_ == now_s) return DeviceStatus::kOk;
  return DeviceStatus::kNoNewData;
}

}  // namespace tvmpc::hw
