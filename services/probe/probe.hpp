#pragma once
// tvmpc_probe logic: subscribe to one topic and print each sample as one JSON line, or publish
// samples given as JSON. A tool, not a real-time service: allocation and iostreams are fine.
// Exit codes: 0 success, 1 timeout / nothing matched / write failed, 2 usage or input error.

#include <iosfwd>
#include <string>

#include "common/dds/participant.hpp"
#include "common/service/shutdown_signal.hpp"

namespace tvmpc::probe {

struct ProbeConfig {
  std::string robot = "mc";
  // Subscribe mode: topic suffix (msg::kAllTopics), stop after `count` samples (0 = never),
  // fail if `timeout_s` passes without a sample (0 = wait forever).
  std::string topic;
  int count = 0;
  double timeout_s = 0.0;
  bool lockstep = false;  // reliable subscription for per-tick topics (as in lockstep runs)
  // Publish mode: topic suffix and the sample as a JSON object (fields not given = 0).
  std::string publish_topic;
  std::string json_text = "{}";
  int repeat = 1;            // samples to write
  double rate_hz = 10.0;     // between repeated samples
  // Wait (up to timeout_s, default 5 s) for this many matched readers before writing;
  // -1 = automatic: 1 for a single sample, 0 when repeating (a stream starts at once).
  int wait_readers = -1;
};

// Subscribes and prints to `out`; diagnostics go to `err`.
int RunSubscribe(const dds::Participant& participant, const ProbeConfig& config,
                 const service::ShutdownSignal& shutdown, std::ostream& out, std::ostream& err);

// Publishes config.repeat samples, then waits until reliable readers acknowledged them.
int RunPublish(const dds::Participant& participant, const ProbeConfig& config,
               const service::ShutdownSignal& shutdown, std::ostream& err);

}  // namespace tvmpc::probe
