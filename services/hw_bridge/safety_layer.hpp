#pragma once
// Safety layer of the hardware bridge, independent of the controllers. Decides each tick what
// reaches the motors, from the newest LowCmd_, the e-stop, signals and the measured joints.
//
// Modes:
//   kDisabled  motors off (flags off, no torque). Initial mode; the only mode in dry run.
//   kEnabling  the last valid command with gains and torque ramped from 0 to 1 over enable_ramp_s
//              (kd blends from damping_kd to the commanded kd so the joints are never undamped).
//   kActive    the last valid command, as sent.
//   kDamping   motors on, kp = 0, tau = 0, kd = damping_kd: the safe mode of every fault.
// Faults (bitmask, LATCHED): command watchdog (no valid command for cmd_timeout_s), bad LowCmd_
// checksum, invalid command (NaN/inf, mode, gains/torque/position out of range), e-stop engaged,
// shutdown signal, joint soft limit exceeded, SPIne link failing. A fault while enabled switches to
// kDamping in the same Step(); a fault while disabled keeps the motors off. Faults clear only on an
// explicit enable request, and only if their causes are gone (e-stop released, a valid command
// younger than cmd_timeout_s, joints inside the soft limits, links healthy, no shutdown). A
// rejected command is never used for the output.
//
// Step() never allocates or throws.
#include <cstdint>

#include "services/hw_bridge/joint_types.hpp"
#include "services/hw_bridge/low_command.hpp"

namespace tvmpc::hw {

enum class SafetyMode : uint8_t { kDisabled, kEnabling, kActive, kDamping };
const char* SafetyModeName(SafetyMode mode);

namespace fault {
constexpr uint32_t kCmdTimeout = 1U << 0;
constexpr uint32_t kBadChecksum = 1U << 1;
constexpr uint32_t kInvalidCommand = 1U << 2;
constexpr uint32_t kEstop = 1U << 3;
constexpr uint32_t kShutdown = 1U << 4;
constexpr uint32_t kSoftLimit = 1U << 5;
constexpr uint32_t kMotorLink = 1U << 6;
}  // namespace fault

struct SafetyConfig {
  double cmd_timeout_s = 0.02;   // watchdog deadline for a fresh valid LowCmd_ [s]
  double enable_ramp_s = 1.0;    // gain/torque ramp after enabling [s]
  bool enable_on_start = false;  // first valid command enables without an explicit request (once)
  bool dry_run = false;          // never enable the motors
  JointTypeVector damping_kd{1.0, 1.0, 1.0};          // [N·m·s/rad] per joint type, damping mode
  JointTypeVector kp_max{150.0, 150.0, 150.0};        // [N·m/rad] commands above are rejected
  JointTypeVector kd_max{10.0, 10.0, 10.0};           // [N·m·s/rad]
  JointTypeVector torque_limit_nm{17.0, 17.0, 26.0};  // |tau_ff| above is rejected [N·m]
  JointTypeVector q_min_rad{-1.2, -3.6, 0.2};         // soft limits per joint type [rad]
  JointTypeVector q_max_rad{1.2, 3.6, 2.9};
  JointTypeVector qd_max_rad_s{40.0, 40.0, 26.0};  // |dq| commands above are rejected [rad/s]
  int max_link_failures = 5;  // consecutive failed exchanges of a board before the link fault
};

struct SafetyInputs {
  double now_s = 0.0;                           // monotonic time [s]
  const LowCommand* command = nullptr;          // newest sample received this tick, nullptr if none
  double command_received_s = 0.0;              // when it was received [s]
  bool estop_engaged = false;                   // current state of the e-stop topic
  bool enable_request = false;                  // explicit (re-)enable request this tick
  bool shutdown_request = false;                // SIGINT/SIGTERM received
  const JointMeasurements* measured = nullptr;  // required
  uint64_t max_consecutive_link_failures = 0;   // over both boards
};

struct SafetyCounters {
  uint64_t commands_accepted = 0;
  uint64_t commands_rejected = 0;  // bad checksum or invalid
  uint64_t enable_requests_refused = 0;
  uint64_t watchdog_trips = 0;
};

struct SafetyOutputs {
  JointCommands commands;  // what the device must write
  SafetyMode mode = SafetyMode::kDisabled;
  uint32_t faults = 0;      // latched fault bits
  uint32_t new_faults = 0;  // bits raised in this Step()
};

// True if every field of `command` is finite and within the configured ranges (checksum not
// considered).
bool IsCommandValid(const SafetyConfig& config, const LowCommand& command);

class SafetyLayer {
 public:
  explicit SafetyLayer(
      const SafetyConfig& config);  // throws std::invalid_argument on inconsistent limits
  void Step(const SafetyInputs& in, SafetyOutputs* out);
  SafetyMode mode() const { return mode_; }
  uint32_t faults() const { return faults_; }
  const SafetyCounters& counters() const { return counters_; }

 private:
  bool CausesCleared(const SafetyInputs& in) const;
  bool InsideSoftLimits(const JointMeasurements& m) const;
  void FillOutput(const SafetyInputs& in, SafetyOutputs* out) const;

  SafetyConfig config_;
  SafetyMode mode_ = SafetyMode::kDisabled;
  uint32_t faults_ = 0;
  bool ever_enabled_ = false;
  bool have_valid_ = false;
  LowCommand last_valid_;
  double last_valid_s_ = -1e300;
  double enable_start_s_ = 0.0;
  SafetyCounters counters_;
};

}  // namespace tvmpc::hw
