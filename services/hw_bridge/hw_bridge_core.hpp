#pragma once
// Core of the hardware bridge (no DDS): one Step() per control tick turns the device readings, the
// newest LowCmd_ and the e-stop/enable/shutdown events into the joint commands to write and the
// LowState to publish.
//
// Inputs with no data yet: before the first command the motors stay off (kDisabled); a stale IMU is
// reported with imu_fault and its last sample (valid = false) but does not stop the motors (the
// estimator decides); a failing SPIne link is a motor fault and, after
// SafetyConfig::max_link_failures exchanges, damping. Step() never allocates or throws.
#include <cstdint>

#include "services/hw_bridge/device.hpp"
#include "services/hw_bridge/imu_device.hpp"
#include "services/hw_bridge/joint_types.hpp"
#include "services/hw_bridge/low_command.hpp"
#include "services/hw_bridge/safety_layer.hpp"

namespace tvmpc::hw {

struct HwBridgeInputs {
  double now_s = 0.0;     // monotonic time [s]
  uint64_t stamp_ns = 0;  // measurement time stamped into LowState_ [ns]
  JointMeasurements joints;
  DeviceStatus spine_status = DeviceStatus::kNotActive;
  uint64_t max_consecutive_link_failures = 0;
  ImuMeasurement imu;
  DeviceStatus imu_status = DeviceStatus::kNotActive;
  const LowCommand* command = nullptr;  // newest LowCmd_ received since the last Step(), or nullptr
  double command_received_s = 0.0;
  bool estop_engaged = false;
  bool enable_request = false;
  bool shutdown_request = false;
};

// The LowState_ content, DDS-free (msg_translation.hpp maps the booleans to the status bits).
struct BridgeLowState {
  uint64_t tick = 0;
  uint64_t stamp_ns = 0;
  JointMeasurements joints;
  ImuMeasurement imu;
  bool cmd_timeout = false;  // watchdog tripped (latched until re-enable)
  bool cmd_bad_checksum =
      false;                 // a LowCmd_ was rejected for its checksum (latched until re-enable)
  bool estop = false;        // e-stop engaged or shutdown in progress
  bool imu_fault = false;    // IMU stale or invalid
  bool motor_fault = false;  // SPIne exchange failed this tick or the link fault is latched
};

struct HwBridgeOutputs {
  JointCommands commands;
  BridgeLowState low_state;
  SafetyMode mode = SafetyMode::kDisabled;
  uint32_t faults = 0;
  uint32_t new_faults = 0;
};

class HwBridgeCore {
 public:
  explicit HwBridgeCore(const SafetyConfig& safety);
  void Step(const HwBridgeInputs& in, HwBridgeOutputs* out);
  const SafetyLayer& safety() const { return safety_; }
  uint64_t tick() const { return tick_; }

 private:
  SafetyLayer safety_;
  SafetyOutputs safety_out_;
  uint64_t tick_ = 0;
};

}  // namespace tvmpc::hw
