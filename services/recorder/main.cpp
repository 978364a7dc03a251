// tvmpc_recorder: records every tvmpc topic of rt/<robot>/ into a JSON-lines log
// (services/recorder/log_format.hpp: header line, then {"t", "topic", "data"} per sample), or with
// --replay republishes a log with its original timing (scaled by --rate), after waiting up to
// 2 s for every replayed topic to have a subscriber. Wiring only.
//
// Readers: best-effort deep queues for the periodic topics (they match the writers of either time
// mode and never hold a lockstep run back; if the recorder cannot keep up, samples are dropped and
// counted in the heartbeat, never queued without bound), the latched topics as late joiners
// (they get the last sample), diagnostics reliably. The log is flushed every 0.5 s and at exit.
// Heartbeat counters: 0 samples written, 1 bytes written, 2 samples lost (DDS sample-lost status).
// Exit status: 0 after SIGINT/SIGTERM or the end of a replay, 1 setup error (file, topic), 2 usage.
#include <cstdio>
#include <algorithm>
#include <fstream>
#include <map>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "common/dds/dds.hpp"
#include "common/dds/json_codec.hpp"
#include "common/dds/topic_dispatch.hpp"
#include "common/service/clock.hpp"
#include "common/service/heartbeat.hpp"
#include "common/service/options.hpp"
#include "common/service/shutdown_signal.hpp"
#include "services/recorder/log_format.hpp"

namespace tvmpc::recorder {
namespace {

constexpr int64_t kWaitNs = 50'000'000;
constexpr int64_t kFlushNs = 500'000'000;
constexpr int64_t kReplayDiscoveryNs = 2'000'000'000;

struct Flags {
  std::string output;
  std::string replay;
  double rate = 1.0;
  std::vector<std::string> topics;  // empty = all
};

bool Periodic(const std::string& suffix) {
  return suffix == msg::topic::kLowState || suffix == msg::topic::kLowCmd || suffix == msg::topic::kBodyState ||
         suffix == msg::topic::kMpcPlan || suffix == msg::topic::kGroundTruth;
}

class Channel {
 public:
  virtual ~Channel() = default;
  // Writes every pending sample as a record line; returns the number written.
  virtual size_t Drain(double t_s, std::ostream& out, uint64_t* bytes) = 0;
  virtual int64_t lost() const = 0;
};

template <typename T>
class TypedChannel final : public Channel {
 public:
  TypedChannel(const dds::Participant& participant, const std::string& robot, const std::string& suffix,
               dds::WaitSet* waitset, size_t token)
      : suffix_(suffix),
        topic_(participant, msg::TopicName(robot, suffix)),
        reader_(participant, topic_, Qos(suffix), 64) {
    waitset->Attach(reader_, token);
  }
  size_t Drain(double t_s, std::ostream& out, uint64_t* bytes) override {
    return reader_.TakeEach([&](const T& sample) {
      line_ = RecordLine(t_s, suffix_, msg::ToJsonLine(sample));
      out << line_ << '\n';
      *bytes += line_.size() + 1;
    });
  }
  int64_t lost() const override { return reader_.samples_lost_count(); }

 private:
  static dds::QosSettings Qos(const std::string& suffix) {
    dds::QosSettings q = dds::TopicQos(suffix, false, false);
    if (Periodic(suffix)) q.history_depth = 4096;
    return q;
  }
  std::string suffix_;
  dds::Topic<T> topic_;
  dds::Reader<T> reader_;
  std::string line_;
};

class Publisher {
 public:
  virtual ~Publisher() = default;
  virtual bool Publish(const nlohmann::ordered_json& data) = 0;
  virtual int32_t matched_readers() const = 0;
};

template <typename T>
class TypedPublisher final : public Publisher {
 public:
  TypedPublisher(const dds::Participant& participant, const std::string& robot, const std::string& suffix)
      : topic_(participant, msg::TopicName(robot, suffix)),
        writer_(participant, topic_, dds::TopicQos(suffix, false, true)) {}
  bool Publish(const nlohmann::ordered_json& data) override {
    msg::FromJson(data, &sample_);
    return writer_.Write(sample_);
  }
  int32_t matched_readers() const override { return writer_.matched_readers(); }

 private:
  dds::Topic<T> topic_;
  dds::Writer<T> writer_;
  T sample_{};
};

std::vector<std::string> SelectedTopics(const Flags& flags) {
  std::vector<std::string> topics;
  if (flags.topics.empty()) {
    for (const char* t : msg::kAllTopics) topics.emplace_back(t);
    return topics;
  }
  for (const std::string& t : flags.topics) {
    if (!msg::DispatchTopic(t, [](auto) {})) throw std::runtime_error("--topics: '" + t + "' is not a tvmpc topic");
    topics.push_back(t);
  }
  return topics;
}

int Record(const service::Options& options, const Flags& flags) {
  const service::Logger log = service::MakeLogger(options);
  service::ShutdownSignal shutdown;
  std::ofstream out(flags.output, std::ios::out | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write the log file '" + flags.output + "'");
  dds::Participant participant(options.domain);
  dds::WaitSet waitset(participant);
  const std::vector<std::string> topics = SelectedTopics(flags);
  std::vector<std::unique_ptr<Channel>> channels;
  for (const std::string& suffix : topics) {
    msg::DispatchTopic(suffix, [&](auto tag) {
      using T = typename decltype(tag)::type;
      channels.push_back(std::make_unique<TypedChannel<T>>(participant, options.robot, suffix, &waitset, channels.size()));
    });
  }
  service::Heartbeat heartbeat(participant, options.robot, options.service_name);
  heartbeat.SetState(msg::Lifecycle::kActive);
  heartbeat.PublishNow();
  LogHeader header;
  header.robot = options.robot;
  header.domain = options.domain;
  header.start_wall_ns = service::WallNs();
  header.topics = topics;
  out << HeaderLine(header) << '\n';
  log.Info("recording", {{"output", flags.output}, {"topics", static_cast<long long>(topics.size())}});

  const int64_t start_ns = service::MonotonicNs();
  int64_t last_flush_ns = start_ns;
  uint64_t samples = 0, bytes = 0;
  std::vector<size_t> tokens(channels.size() + 1);
  auto drain = [&] {
    const int64_t now_ns = service::MonotonicNs();
    const double t_s = static_cast<double>(now_ns - start_ns) * 1e-9;
    for (auto& c : channels) samples += c->Drain(t_s, out, &bytes);
    return now_ns;
  };
  while (!shutdown.requested()) {
    waitset.Wait(kWaitNs, tokens.data(), tokens.size());
    const int64_t now_ns = drain();
    if (now_ns - last_flush_ns > kFlushNs) {
      out.flush();
      last_flush_ns = now_ns;
      int64_t lost = 0;
      for (auto& c : channels) lost += c->lost();
      heartbeat.SetCounter(2, lost);
      if (!out) heartbeat.SetError("log write failed");
    }
    heartbeat.SetCounter(0, static_cast<int64_t>(samples));
    heartbeat.SetCounter(1, static_cast<int64_t>(bytes));
    heartbeat.Update();
  }
  drain();
  out.flush();
  log.Info("stopped", {{"samples", static_cast<long long>(samples)}, {"bytes", static_cast<long long>(bytes)},
                       {"output", flags.output}});
  return out ? 0 : 1;
}

int Replay(const service::Options& options, const Flags& flags) {
  const service::Logger log = service::MakeLogger(options);
  service::ShutdownSignal shutdown;
  std::ifstream in(flags.replay);
  if (!in) throw std::runtime_error("cannot read the log file '" + flags.replay + "'");
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("'" + flags.replay + "' is empty");
  const LogHeader header = ParseHeader(line);
  dds::Participant participant(options.domain);
  service::Heartbeat heartbeat(participant, options.robot, options.service_name);
  heartbeat.SetState(msg::Lifecycle::kActive);
  heartbeat.PublishNow();
  std::map<std::string, std::unique_ptr<Publisher>> publishers;
  const std::vector<std::string> wanted = SelectedTopics(flags);
  for (const std::string& suffix : header.topics) {
    if (std::find(wanted.begin(), wanted.end(), suffix) == wanted.end()) continue;
    if (!msg::DispatchTopic(suffix, [&](auto tag) {
          using T = typename decltype(tag)::type;
          publishers[suffix] = std::make_unique<TypedPublisher<T>>(participant, options.robot, suffix);
        })) {
      throw std::runtime_error(flags.replay + ": header names unknown topic '" + suffix + "'");
    }
  }
  // Give subscribers that start together with the replay time to be discovered (up to 2 s).
  const int64_t discovery_deadline = service::MonotonicNs() + kReplayDiscoveryNs;
  auto all_matched = [&] {
    for (const auto& [suffix, p] : publishers) {
      if (p->matched_readers() == 0) return false;
    }
    return true;
  };
  while (!all_matched() && service::MonotonicNs() < discovery_deadline && !shutdown.requested()) {
    heartbeat.Update();
    shutdown.SleepFor(0.05);
  }
  log.Info("replaying", {{"log", flags.replay}, {"rate", flags.rate}, {"robot", options.robot}});
  const int64_t start_ns = service::MonotonicNs();
  int line_number = 1;
  uint64_t published = 0;
  double first_t = -1;
  while (!shutdown.requested() && std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const LogRecord record = ParseRecord(line, line_number);
    const auto p = publishers.find(record.topic);
    if (p == publishers.end()) continue;
    if (first_t < 0) first_t = record.t_s;
    const auto due_ns = start_ns + static_cast<int64_t>((record.t_s - first_t) / flags.rate * 1e9);
    while (!shutdown.requested()) {
      const int64_t wait_ns = due_ns - service::MonotonicNs();
      if (wait_ns <= 0) break;
      heartbeat.Update();
      shutdown.SleepFor(std::min<double>(static_cast<double>(wait_ns) * 1e-9, 0.05));
    }
    try {
      if (p->second->Publish(record.data)) ++published;
    } catch (const std::exception& e) {
      throw std::runtime_error(flags.replay + ": line " + std::to_string(line_number) + ": " + e.what());
    }
    heartbeat.SetCounter(0, static_cast<int64_t>(published));
    heartbeat.Update();
  }
  log.Info("replay done", {{"published", static_cast<long long>(published)}, {"lines", line_number}});
  return 0;
}

}  // namespace
}  // namespace tvmpc::recorder

int main(int argc, char** argv) {
  CLI::App extra;
  tvmpc::recorder::Flags flags;
  auto* output = extra.add_option("--output", flags.output, "write the log (JSON lines) to this file");
  auto* replay = extra.add_option("--replay", flags.replay, "republish this log instead of recording")
                     ->check(CLI::ExistingFile);
  output->excludes(replay);
  extra.add_option("--rate", flags.rate, "replay speed factor (2 = twice as fast)")->check(CLI::PositiveNumber);
  extra.add_option("--topics", flags.topics, "only these topic suffixes (default: every tvmpc topic)")->delimiter(',');
  auto options = tvmpc::service::ParseOptions(argc, argv, "recorder", "Recorder: every topic to a JSON-lines log, or --replay",
                                              &extra);
  if (options.exit_code) return *options.exit_code;
  if (!options.sets.empty() || !options.config_path.empty()) {
    std::fprintf(stderr, "recorder: error: --config/--set: this program reads no config file\n");
    return 2;
  }
  if (flags.output.empty() && flags.replay.empty()) {
    std::cerr << "recorder: error: --output FILE or --replay FILE is required (see --help)\n";
    return 2;
  }
  try {
    return flags.replay.empty() ? tvmpc::recorder::Record(options, flags) : tvmpc::recorder::Replay(options, flags);
  } catch (const std::exception& e) {
    std::cerr << "recorder: error: " << e.what() << "\n";
    return 1;
  }
}
