#pragma once
// The three processes of the WBC integration tests, in lockstep on one DDS domain (loopback
// config): tvmpc_sim_bridge (folded start), tvmpc_state_estimator and tvmpc_wbc_service with the
// given config. Each is a ChildProcess: stopped (SIGTERM, then SIGKILL) when the stack dies,
// also when an assertion fails. Log files (fresh per stack) are in the test's temp dir.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/support/child_process.hpp"

namespace tvmpc::wbc_service::testing {

inline std::string FreshLog(const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name + ".log";
  std::remove(path.c_str());
  return path;
}

struct ProcessStack {
  ProcessStack(unsigned domain, const std::string& wbc_config, const std::string& log_prefix)
      : sim({tvmpc::testing::BuiltExecutable("sim_bridge/tvmpc_sim_bridge"), "--config",
             Source("configs/sim_bridge.yaml"), "--lockstep", "--initial", "folded", "--domain", Domain(domain)},
            FreshLog(log_prefix + "_sim")),
        estimator({tvmpc::testing::BuiltExecutable("services/state_estimator/tvmpc_state_estimator"), "--config",
                   Source("configs/state_estimator.yaml"), "--lockstep", "--domain", Domain(domain)},
                  FreshLog(log_prefix + "_estimator")),
        wbc({tvmpc::testing::BuiltExecutable("services/wbc/tvmpc_wbc_service"), "--config", Source(wbc_config),
             "--lockstep", "--domain", Domain(domain)},
            FreshLog(log_prefix + "_wbc")) {}

  // Sets CYCLONEDDS_URI (before any participant) and returns the domain string.
  static std::string Domain(unsigned domain) {
    setenv("CYCLONEDDS_URI", ("file://" + Source("configs/dds/loopback.xml")).c_str(), 1);
    return std::to_string(domain);
  }
  static std::string Source(const std::string& relative) { return std::string(TVMPC_SOURCE_DIR) + "/" + relative; }

  std::string Logs() const {
    using tvmpc::testing::ReadTextFile;
    return "--- wbc\n" + ReadTextFile(wbc.log_path()) + "--- estimator\n" + ReadTextFile(estimator.log_path()) +
           "--- sim\n" + ReadTextFile(sim.log_path());
  }

  tvmpc::testing::ChildProcess sim;
  tvmpc::testing::ChildProcess estimator;
  tvmpc::testing::ChildProcess wbc;
};

}  // namespace tvmpc::wbc_service::testing
