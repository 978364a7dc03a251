#pragma once
// Test support for C++ multi-process tests: a child process that is always stopped (SIGTERM, then
// SIGKILL after a grace period, then reaped) when the object dies — also when an assertion fails —
// and a DDS domain id per test that parallel tests do not share.
#include <sys/types.h>

#include <string>
#include <vector>

namespace tvmpc::testing {

class ChildProcess {
 public:
  // fork + execv(argv[0], argv); stdout and stderr go to log_path (appended). Throws
  // std::runtime_error if the executable does not exist or fork fails.
  ChildProcess(std::vector<std::string> argv, const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void Signal(int sig) const;
  // Exit status; -1 if killed by a signal; -2 if still running after timeout_s.
  int WaitExit(double timeout_s);
  bool running();
  // Stops the child now (SIGTERM, SIGKILL after grace_s) and reaps it.
  void Stop(double grace_s = 3.0);
  const std::string& log_path() const { return log_path_; }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string log_path_;
};

// Whole contents of a file ("" if it cannot be read).
std::string ReadTextFile(const std::string& path);

// A domain id in 1..230 from the pid and a per-test salt.
unsigned TestDomainId(unsigned salt);

// Absolute path of a built executable: TVMPC_BINARY_DIR "/" relative.
std::string BuiltExecutable(const std::string& relative);

}  // namespace tvmpc::testing
