#pragma once
// Test support for C++ multi-process tests: a child process that is always stopped (SIGTERM, then
// SIGKILL after a grace period, then reaped) when the object dies — also when an assertion fails —
// and the file helpers such tests need. DDS domain ids for tests: common/dds/domain_id.hpp
// (dds::UniqueDomainId).
#include <sys/types.h>

#include <string>
#include <vector>

namespace tvmpc::testing {

class ChildProcess {
 public:
  // fork + execv(argv[0], argv) with this process's environment; stdout and stderr both go to
  // log_path (appended). The child gets SIGKILL if the test process dies. Throws
  // std::runtime_error if argv[0] is not an executable or fork fails.
  ChildProcess(std::vector<std::string> argv, const std::string& log_path);
  // As above with stdout appended to stdout_path and stderr to stderr_path (read them back with
  // ReadStdout()/ReadStderr(), also while the child runs).
  ChildProcess(std::vector<std::string> argv, const std::string& stdout_path, const std::string& stderr_path);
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
  // SIGKILL now (no chance to clean up, e.g. to test liveliness loss) and reap.
  void Kill();
  // The stdout file (the single log of the two-argument constructor).
  const std::string& log_path() const { return stdout_path_; }
  const std::string& stderr_path() const { return stderr_path_; }
  std::string ReadStdout() const;
  std::string ReadStderr() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  std::string stdout_path_;
  std::string stderr_path_;
};

// Whole contents of a file, byte for byte ("" if it cannot be read).
std::string ReadTextFile(const std::string& path);

// Waits up to timeout_s for `path` to exist; false on timeout.
bool WaitForFile(const std::string& path, double timeout_s);

// A new empty directory /tmp/<prefix>XXXXXX (mkdtemp); throws std::runtime_error on failure.
std::string MakeTempDir(const std::string& prefix);

// Absolute path of a built executable: TVMPC_BINARY_DIR "/" relative.
std::string BuiltExecutable(const std::string& relative);

}  // namespace tvmpc::testing
