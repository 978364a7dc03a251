#include "tests/support/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <utility>

namespace tvmpc::testing {

namespace {

using Clock = std::chrono::steady_clock;

// In the forked child: point `target_fd` at `path` (appended). Failure leaves the inherited fd.
void RedirectTo(const std::string& path, int target_fd) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) return;
  dup2(fd, target_fd);
  close(fd);
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, const std::string& log_path)
    : ChildProcess(std::move(argv), log_path, log_path) {}

ChildProcess::ChildProcess(std::vector<std::string> argv, const std::string& stdout_path,
                           const std::string& stderr_path)
    : stdout_path_(stdout_path), stderr_path_(stderr_path) {
  if (argv.empty() || access(argv[0].c_str(), X_OK) != 0) {
    throw std::runtime_error("ChildProcess: not an executable: " + (argv.empty() ? std::string() : argv[0]));
  }
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) throw std::runtime_error("ChildProcess: fork failed");
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test process
    if (getppid() != parent) _exit(127);
    RedirectTo(stdout_path, STDOUT_FILENO);
    RedirectTo(stderr_path, STDERR_FILENO);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
}

ChildProcess::~ChildProcess() { Stop(); }

void ChildProcess::Signal(int sig) const {
  if (pid_ > 0 && !reaped_) kill(pid_, sig);
}

bool ChildProcess::running() {
  if (pid_ <= 0 || reaped_) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) {
    reaped_ = true;
    return false;
  }
  return true;
}

int ChildProcess::WaitExit(double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (Clock::now() > deadline) return -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (pid_ <= 0) return -1;
  return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
}

void ChildProcess::Stop(double grace_s) {
  if (!running()) return;
  Signal(SIGTERM);
  if (WaitExit(grace_s) == -2) Kill();
}

void ChildProcess::Kill() {
  if (!running()) return;
  Signal(SIGKILL);
  if (waitpid(pid_, &status_, 0) == pid_) reaped_ = true;
}

std::string ChildProcess::ReadStdout() const { return ReadTextFile(stdout_path_); }
std::string ChildProcess::ReadStderr() const { return ReadTextFile(stderr_path_); }

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool WaitForFile(const std::string& path, double timeout_s) {
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (access(path.c_str(), F_OK) != 0) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

std::string MakeTempDir(const std::string& prefix) {
  std::string pattern = "/tmp/" + prefix + "XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("MakeTempDir: mkdtemp failed for " + pattern);
  return pattern;
}

std::string BuiltExecutable(const std::string& relative) { return std::string(TVMPC_BINARY_DIR) + "/" + relative; }

}  // namespace tvmpc::testing
