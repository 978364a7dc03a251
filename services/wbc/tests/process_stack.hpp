#pragma once
// The three processes of the WBC integration tests, on one DDS domain (loopback config), in
// lockstep (default) or real time: tvmpc_sim_bridge (folded start), tvmpc_state_estimator and
// tvmpc_wbc_service with the given config. Each is a ChildProcess: stopped (SIGTERM, then SIGKILL) when the stack dies,
// also when an assertion fails. Log files (fresh per stack) are in the test's temp dir.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/dds/dds.hpp"
#include "tests/support/child_process.hpp"

namespace tvmpc::wbc_service::testing {

inline std::string FreshLog(const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name + ".log";
  std::remove(path.c_str());
  return path;
}

struct ProcessStack {
  ProcessStack(unsigned domain, const std::string& wbc_config, const std::string& log_prefix, bool lockstep = true)
      : sim({tvmpc::testing::BuiltExecutable("sim_bridge/tvmpc_sim_bridge"), "--config",
             Source("configs/sim_bridge.yaml"), lockstep ? "--lockstep" : "--realtime", "--initial", "folded",
             "--domain", Domain(domain)},
            FreshLog(log_prefix + "_sim")),
        estimator(Args({tvmpc::testing::BuiltExecutable("services/state_estimator/tvmpc_state_estimator"), "--config",
                        Source("configs/state_estimator.yaml"), "--domain", Domain(domain)},
                       lockstep),
                  FreshLog(log_prefix + "_estimator")),
        wbc(Args({tvmpc::testing::BuiltExecutable("services/wbc/tvmpc_wbc_service"), "--config", Source(wbc_config),
                  "--domain", Domain(domain)},
                 lockstep),
            FreshLog(log_prefix + "_wbc")) {}

  static std::vector<std::string> Args(std::vector<std::string> args, bool lockstep) {
    if (lockstep) args.emplace_back("--lockstep");
    return args;
  }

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

// The test process's own endpoints on the stack's domain: HighCmd_ writer (lockstep QoS or not),
// GroundTruth_ and LowCmd_ readers (best-effort: they match any writer).
struct TestEndpoints {
  TestEndpoints(unsigned domain, bool lockstep)
      : participant(domain),
        cmd_topic(participant, msg::TopicName("mc", msg::topic::kHighCmd)),
        truth_topic(participant, msg::TopicName("mc", msg::topic::kGroundTruth)),
        low_cmd_topic(participant, msg::TopicName("mc", msg::topic::kLowCmd)),
        cmd_writer(participant, cmd_topic, dds::TopicQos(msg::topic::kHighCmd, lockstep, true)),
        truth_reader(participant, truth_topic, dds::TopicQos(msg::topic::kGroundTruth, false, false)),
        low_cmd_reader(participant, low_cmd_topic, dds::TopicQos(msg::topic::kLowCmd, false, false)) {}

  // Follows the ground truth into `truth` until its tick reaches `tick` (false after a minute of wall
  // time); calls on_sample(truth) for every sample taken.
  template <typename OnSample>
  bool WaitTick(uint64_t tick, msg::GroundTruth* truth, OnSample on_sample) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      if (truth_reader.WaitForData(100'000'000) && truth_reader.TakeLatest(truth)) on_sample(*truth);
      if (truth->tick >= tick) return true;
    }
    return false;
  }
  bool WaitTick(uint64_t tick, msg::GroundTruth* truth) {
    return WaitTick(tick, truth, [](const msg::GroundTruth&) {});
  }

  dds::Participant participant;
  dds::Topic<msg::HighCmd> cmd_topic;
  dds::Topic<msg::GroundTruth> truth_topic;
  dds::Topic<msg::LowCmd> low_cmd_topic;
  dds::Writer<msg::HighCmd> cmd_writer;
  dds::Reader<msg::GroundTruth> truth_reader;
  dds::Reader<msg::LowCmd> low_cmd_reader;
};

}  // namespace tvmpc::wbc_service::testing
