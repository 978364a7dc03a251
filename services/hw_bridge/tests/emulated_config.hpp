#pragma once
// The bridge config for emulated devices used by the multi-process tests, derived from the shipped
// configs/hw_bridge.yaml. Child processes, file helpers: tests/support/child_process.hpp.
#include <string>

namespace tvmpc::hw::test {

// Writes dir/hw_bridge.yaml: configs/hw_bridge.yaml with transport emulator-socket, sockets and IMU
// link in `dir`, cmd_timeout_s 0.15 and enable_ramp_s 0.2. Returns its path. Throws if the template
// changed shape.
std::string WriteEmulatedConfig(const std::string& dir);

}  // namespace tvmpc::hw::test
