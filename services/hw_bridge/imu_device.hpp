#pragma once
// LORD MicroStrain 3DM-GX5 IMU on a serial port, streaming MIP 0x80 packets (scaled accel 0x04,
// scaled gyro 0x05, quaternion 0x0A). The IMU must be pre-configured (MicroStrain's tools, saved as
// startup settings) to stream these fields continuously; this driver only listens.
//
// Read() drains the port without blocking, parses, and converts the newest sample to the body
// frame:
//   R_WB = R_W_NED · R_NED_S · R_BSᵀ,  omega_B = R_BS · gyro_S,  a_B = R_BS · accel_S · g0
// where R_BS is the sensor mounting (config `imu.R_body_sensor`), R_W_NED = diag(1, −1, −1) (world
// z up) and R_NED_S is the MIP quaternion (or its conjugate, config `imu.quaternion_direction`).
#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "services/hw_bridge/device.hpp"
#include "services/hw_bridge/mip_protocol.hpp"

namespace tvmpc::hw {

enum class QuaternionDirection {
  kSensorToNed,  // the MIP quaternion rotates sensor-frame vectors into NED (sensor attitude)
  kNedToSensor,  // it rotates NED vectors into the sensor frame (the manual's attitude-matrix
                 // sense)
};

struct ImuConfig {
  std::string device = "/dev/ttyACM0";
  int baud = 921600;
  double timeout_s = 0.05;  // no valid packet for this long -> kStale
  QuaternionDirection quaternion_direction = QuaternionDirection::kSensorToNed;
  Eigen::Matrix3d R_body_sensor = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  double gravity_m_s2 = 9.80665;  // converts the accelerometer's g to m/s²
};

// Body-frame IMU measurement, as published in LowState_ (w, x, y, z quaternion of body to world).
struct ImuMeasurement {
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();  // [rad/s]
  Eigen::Vector3d accel_B = Eigen::Vector3d::Zero();  // specific force [m/s²]
  bool valid = false;                                 // false until the first complete sample
};

// Pure conversion of one sensor sample (tested on its own).
ImuMeasurement ConvertMipSample(const ImuConfig& config, const MipImuSample& sample);

class MicrostrainImu final : public Device {
 public:
  explicit MicrostrainImu(const ImuConfig& config);
  ~MicrostrainImu() override;
  MicrostrainImu(const MicrostrainImu&) = delete;
  MicrostrainImu& operator=(const MicrostrainImu&) = delete;

  // now_s: monotonic time [s]. kOk on a fresh sample, kNoNewData if none this call (the previous
  // one is still returned), kStale after timeout_s without one, kError on a read error.
  DeviceStatus Read(double now_s, ImuMeasurement* out);
  const MipParserCounters& parser_counters() const { return parser_.counters(); }

 protected:
  void OnConfigure() override;
  void OnActivate() override;
  void OnDeactivate() noexcept override;

 private:
  ImuConfig config_;
  int fd_ = -1;
  MipParser parser_;
  MipImuSample sample_;
  ImuMeasurement latest_;
  double last_sample_s_ = -1.0;
  double activated_s_ = -1.0;
};

}  // namespace tvmpc::hw
