// tvmpc_probe: print the samples of one topic as JSON lines, or publish samples given as JSON.
//   tvmpc_probe --domain 7 --topic low_state --count 5 --timeout 2
//   tvmpc_probe --domain 7 --publish high_cmd --json '{"mode": 3, "gait": 1}'
// See services/probe/probe.hpp for exit codes and docs/architecture.md for topics.

#include <cstdio>
#include <iostream>
#include <string>

#include "common/dds/error.hpp"
#include "common/dds/topic_dispatch.hpp"
#include "common/service/options.hpp"
#include "services/probe/probe.hpp"

int main(int argc, char** argv) {
  tvmpc::probe::ProbeConfig config;
  std::string topics;
  for (const char* t : tvmpc::msg::kAllTopics) topics += std::string(topics.empty() ? "" : ", ") + t;

  CLI::App app;
  auto* subscribe = app.add_option("--topic", config.topic, "Topic to subscribe to: " + topics);
  auto* publish = app.add_option("--publish", config.publish_topic, "Topic to publish to instead");
  subscribe->excludes(publish);
  app.add_option("--count", config.count, "Exit 0 after this many samples (0 = never)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  app.add_option("--timeout", config.timeout_s,
                 "Subscribe: exit 1 after this many seconds without a sample (0 = never). "
                 "Publish: limit for matching and acknowledgement (default 5)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--json", config.json_text,
                 "Publish: the sample as a JSON object, fields not given = 0. Subscribe: accepted, "
                 "output is always one JSON line per sample")
      ->expected(0, 1);
  app.add_flag("--lockstep", config.lockstep, "Subscribe reliably to per-tick topics");
  app.add_option("--repeat", config.repeat, "Publish: number of samples")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--rate", config.rate_hz, "Publish: samples per second when repeating")
      ->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--wait-readers", config.wait_readers,
                 "Publish: wait for this many matched readers before writing (0 = don't; "
                 "default 1 for one sample, 0 with --repeat > 1)")
      ->check(CLI::NonNegativeNumber);

  const auto options = tvmpc::service::ParseOptions(
      argc, argv, "tvmpc_probe", "Print the samples of a tvmpc topic as JSON lines, or publish one",
      &app);
  if (options.exit_code) return *options.exit_code;
  if (!options.sets.empty() || !options.config_path.empty()) {
    std::fprintf(stderr, "tvmpc_probe: error: --config/--set: this program reads no config file\n");
    return 2;
  }
  if (config.topic.empty() == config.publish_topic.empty()) {
    std::cerr << "tvmpc_probe: error: give exactly one of --topic or --publish (see --help)\n";
    return 2;
  }
  if (config.json_text.empty()) config.json_text = "{}";
  config.robot = options.robot;

  try {
    tvmpc::service::ShutdownSignal shutdown;
    tvmpc::dds::Participant participant(options.domain);
    if (!config.topic.empty()) {
      return tvmpc::probe::RunSubscribe(participant, config, shutdown, std::cout, std::cerr);
    }
    return tvmpc::probe::RunPublish(participant, config, shutdown, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "tvmpc_probe: error: " << e.what() << "\n";
    return 2;
  }
}
