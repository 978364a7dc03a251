// The shipped configs/hw_bridge.yaml loads with the documented values; strictness names file and
// key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include "common/config/yaml_config.hpp"
#include "services/hw_bridge/hw_bridge_config.hpp"

namespace tvmpc::hw {
namespace {

const std::string kShipped = std::string(TVMPC_SOURCE_DIR) + "/configs/hw_bridge.yaml";

std::string Shipped() {
  std::ifstream f(kShipped);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// Loads the shipped text with `from` replaced by `to`; returns the ConfigError message ("" if it
// loaded).
std::string LoadModified(const std::string& from, const std::string& to) {
  std::string text = Shipped();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "template changed";
  text.replace(at, from.size(), to);
  const std::string path = "/tmp/tvmpc_hw_config_test_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << text;
  std::string message;
  try {
    LoadHwBridgeConfig(path);
  } catch (const config::ConfigError& e) {
    message = e.what();
  }
  std::remove(path.c_str());
  return message;
}

TEST(HwBridgeConfig, ShippedFileLoads) {
  const HwBridgeConfig c = LoadHwBridgeConfig(kShipped);
  EXPECT_EQ(c.rate_hz, 500.0);
  EXPECT_FALSE(c.dry_run);
  EXPECT_EQ(c.spine.transport, SpineTransportKind::kSpidev);
  EXPECT_EQ(c.spine.devices[1], "/dev/spidev0.1");
  EXPECT_EQ(c.spine.speed_hz, 6000000);
  EXPECT_EQ(c.conventions.knee_scale[1], 0.6429);
  EXPECT_EQ(c.conventions.hip_sign[2], -1.0);
  EXPECT_EQ(c.conventions.torque_limit_nm[2], 26.0);
  EXPECT_EQ(c.safety.torque_limit_nm[2], 26.0);  // one source for the limit
  EXPECT_EQ(c.imu.baud, 921600);
  EXPECT_EQ(c.imu.R_body_sensor(1, 1), -1.0);
  EXPECT_FALSE(c.safety.enable_on_start);
  EXPECT_EQ(c.safety.cmd_timeout_s, 0.02);
}

TEST(HwBridgeConfig, ErrorsNameTheKey) {
  EXPECT_NE(LoadModified("dry_run: false", "dry_run: false\nextra_key: 1").find("extra_key"),
            std::string::npos);
  EXPECT_NE(
      LoadModified("abad_sign: [-1, -1, 1, 1]", "abad_sign: [-1, -2, 1, 1]").find("abad_sign"),
      std::string::npos);
  EXPECT_NE(LoadModified("transport: spidev", "transport: usb").find("transport"),
            std::string::npos);
  EXPECT_NE(LoadModified("[1, 0, 0,  0, -1, 0,  0, 0, -1]", "[1, 0, 0,  0, 1, 0,  0, 0, -1]")
                .find("R_body_sensor"),
            std::string::npos);
  EXPECT_NE(LoadModified("damping_kd: [1.0, 1.0, 1.0]", "damping_kd: [1.0, 20.0, 1.0]")
                .find("damping_kd"),
            std::string::npos);
  EXPECT_NE(LoadModified("  max_link_failures: 5\n", "").find("max_link_failures"),
            std::string::npos);
  EXPECT_EQ(LoadModified("rate_hz: 500.0", "rate_hz: 1000.0"), "");
}

// The emulated-devices config differs from the robot's only in transport, device paths and
// enable_on_start.
TEST(HwBridgeConfig, EmulatedConfigMatchesTheRobotConfig) {
  const HwBridgeConfig robot = LoadHwBridgeConfig(kShipped);
  const HwBridgeConfig emulated =
      LoadHwBridgeConfig(std::string(TVMPC_SOURCE_DIR) + "/configs/hw_bridge_emulated.yaml");
  EXPECT_EQ(emulated.spine.transport, SpineTransportKind::kEmulatorSocket);
  EXPECT_TRUE(emulated.safety.enable_on_start);
  EXPECT_EQ(emulated.rate_hz, robot.rate_hz);
  EXPECT_EQ(emulated.dry_run, robot.dry_run);
  EXPECT_EQ(emulated.conventions.knee_scale, robot.conventions.knee_scale);
  EXPECT_EQ(emulated.conventions.hip_offset_rad, robot.conventions.hip_offset_rad);
  EXPECT_EQ(emulated.conventions.knee_offset_rad, robot.conventions.knee_offset_rad);
  EXPECT_EQ(emulated.imu.R_body_sensor, robot.imu.R_body_sensor);
  EXPECT_EQ(emulated.safety.cmd_timeout_s, robot.safety.cmd_timeout_s);
  EXPECT_EQ(emulated.safety.kp_max, robot.safety.kp_max);
  EXPECT_EQ(emulated.safety.q_max_rad, robot.safety.q_max_rad);
  EXPECT_EQ(emulated.safety.damping_kd, robot.safety.damping_kd);
}

}  // namespace
}  // namespace tvmpc::hw
