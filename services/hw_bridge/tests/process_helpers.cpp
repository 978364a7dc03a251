#include "services/hw_bridge/tests/process_helpers.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

namespace tvmpc::hw::test {

using Clock = std::chrono::steady_clock;

Child::Child(std::vector<std::string> argv, const std::string& log_path) {
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // even if the test binary itself crashes
    if (std::freopen(log_path.c_str(), "w", stderr) == nullptr) std::_Exit(126);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    std::_Exit(127);
  }
}

Child::~Child() {
  if (pid_ <= 0 || exited_) return;
  ::kill(pid_, SIGTERM);
  if (WaitExit(3.0) == -2) {
    ::kill(pid_, SIGKILL);
    WaitExit(3.0);
  }
}

void Child::Signal(int sig) const {
  if (!exited_) ::kill(pid_, sig);
}

int Child::WaitExit(double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  do {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exited_ = true;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  } while (Clock::now() < end);
  return -2;
}

std::string ReadFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

std::string WriteEmulatedConfig(const std::string& dir) {
  std::string text = ReadFile(std::string(TVMPC_SOURCE_DIR) + "/configs/hw_bridge.yaml");
  auto replace = [&text](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos)
      throw std::runtime_error("configs/hw_bridge.yaml lacks '" + from + "'");
    text.replace(at, from.size(), to);
  };
  replace("transport: spidev", "transport: emulator-socket");
  replace("[/dev/spidev0.0, /dev/spidev0.1]", "[" + dir + "/spine0.sock, " + dir + "/spine1.sock]");
  replace("device: /dev/ttyACM0", "device: " + dir + "/imu");
  replace("cmd_timeout_s: 0.02", "cmd_timeout_s: 0.15");  // tolerant of a loaded machine
  replace("enable_ramp_s: 1.0", "enable_ramp_s: 0.2");
  const std::string path = dir + "/hw_bridge.yaml";
  std::ofstream(path) << text;
  return path;
}

bool WaitForFile(const std::string& path, double timeout_s) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (::access(path.c_str(), F_OK) != 0) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

unsigned TestDomain(int salt) { return static_cast<unsigned>(1 + (::getpid() * 7 + salt) % 229); }

}  // namespace tvmpc::hw::test
