#pragma once
// Helpers of the multi-process tests: a child process that is always stopped, file reading, and the
// bridge config for emulated devices derived from configs/hw_bridge.yaml.
#include <sys/types.h>

#include <string>
#include <vector>

namespace tvmpc::hw::test {

// A child process (fork + execv, stderr to log_path) that is sent SIGTERM, then SIGKILL after 3 s,
// and reaped when this object dies — also when a test assertion fails.
class Child {
 public:
  Child(std::vector<std::string> argv, const std::string& log_path);
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  void Signal(int sig) const;
  // Exit status, -1 for death by a signal, -2 if still running after timeout_s.
  int WaitExit(double timeout_s);

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
};

std::string ReadFile(const std::string& path);

// Writes dir/hw_bridge.yaml: configs/hw_bridge.yaml with transport emulator-socket, sockets and IMU
// link in `dir`, cmd_timeout_s 0.15 and enable_ramp_s 0.2. Returns its path. Throws if the template
// changed shape.
std::string WriteEmulatedConfig(const std::string& dir);

// Waits up to timeout_s for `path` to exist.
bool WaitForFile(const std::string& path, double timeout_s);

// A DDS domain id in 1..230 derived from the pid and `salt`, so parallel tests do not collide.
unsigned TestDomain(int salt);

}  // namespace tvmpc::hw::test
