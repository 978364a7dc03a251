#pragma once
// Typed configuration of the hardware bridge (configs/hw_bridge.yaml; every key is documented in
// docs/hardware.md). LoadHwBridgeConfig throws tvmpc::config::ConfigError naming the file and key.
#include <array>
#include <string>
#include <vector>

#include "services/hw_bridge/imu_device.hpp"
#include "services/hw_bridge/joint_conventions.hpp"
#include "services/hw_bridge/safety_layer.hpp"

namespace tvmpc::hw {

enum class SpineTransportKind {
  kSpidev,          // the real boards on /dev/spidevB.C
  kEmulatorSocket,  // EMULATED boards: AF_UNIX SOCK_SEQPACKET sockets served by tvmpc_hw_emulator
};

struct SpineConfig {
  SpineTransportKind transport = SpineTransportKind::kSpidev;
  std::array<std::string, kNumBoards> devices{"/dev/spidev0.0",
                                              "/dev/spidev0.1"};  // board 0: FR+FL
  int speed_hz = 6000000;
  int emulator_timeout_ms = 5;  // reply deadline of an emulated board
};

struct HwBridgeConfig {
  double rate_hz = 500.0;  // control tick rate (one SPIne exchange and one LowState_ per tick)
  bool dry_run = false;    // read sensors, never enable the motors (also --dry-run)
  double shutdown_damping_s = 0.5;  // on SIGINT/SIGTERM: damp this long, then motors off and exit
  SpineConfig spine;
  JointConventions conventions;
  ImuConfig imu;
  SafetyConfig safety;  // safety.torque_limit_nm is copied from conventions.torque_limit_nm
};

HwBridgeConfig LoadHwBridgeConfig(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace tvmpc::hw
