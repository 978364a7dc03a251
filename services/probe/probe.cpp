#include "services/probe/probe.hpp"

#include <ostream>

#include "common/dds/json_codec.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topic_dispatch.hpp"
#include "common/dds/writer.hpp"
#include "common/service/clock.hpp"

namespace tvmpc::probe {
namespace {

constexpr int64_t kSliceNs = 100'000'000;       // poll the shutdown flag every 100 ms
constexpr double kDefaultPublishTimeoutS = 5.0;
constexpr int kSubscribeDepth = 256;            // keep every sample of a burst

template <typename T>
int Subscribe(const dds::Participant& participant, const ProbeConfig& config,
              const service::ShutdownSignal& shutdown, std::ostream& out, std::ostream& err) {
  const std::string name = msg::TopicName(config.robot, config.topic);
  dds::Topic<T> topic(participant, name);
  dds::QosSettings qos = dds::TopicQos(config.topic, config.lockstep, false);
  qos.history_depth = std::max(qos.history_depth, kSubscribeDepth);
  dds::Reader<T> reader(participant, topic, qos, 32);
  int received = 0;
  int64_t last_progress_ns = service::MonotonicNs();
  while (!shutdown.requested()) {
    if (reader.WaitForData(kSliceNs)) {
      reader.TakeEach([&](const T& sample) {
        if (config.count > 0 && received >= config.count) return;
        out << msg::ToJsonLine(sample) << '\n';
        ++received;
      });
      out.flush();
      last_progress_ns = service::MonotonicNs();
      if (config.count > 0 && received >= config.count) return 0;
    }
    if (config.timeout_s > 0.0 &&
        service::MonotonicNs() - last_progress_ns > static_cast<int64_t>(config.timeout_s * 1e9)) {
      err << "tvmpc_probe: timeout: no sample on " << name << " for " << config.timeout_s
          << " s (received " << received << ", matched writers " << reader.matched_writers()
          << ")\n";
      return 1;
    }
  }
  if (config.count > 0) {
    err << "tvmpc_probe: interrupted after " << received << " of " << config.count
        << " samples on " << name << "\n";
    return 1;
  }
  return 0;
}

template <typename T>
int Publish(const dds::Participant& participant, const ProbeConfig& config,
            const service::ShutdownSignal& shutdown, std::ostream& err) {
  T sample{};
  try {
    msg::FromJsonText(config.json_text, &sample);
  } catch (const msg::JsonCodecError& e) {
    err << "tvmpc_probe: error: --json for " << config.publish_topic << ": " << e.what() << "\n";
    return 2;
  }
  const std::string name = msg::TopicName(config.robot, config.publish_topic);
  dds::Topic<T> topic(participant, name);
  // Per-tick topics are written reliably so that both best-effort and lockstep readers match.
  dds::QosSettings qos = dds::TopicQos(config.publish_topic, true, true);
  dds::Writer<T> writer(participant, topic, qos);
  const double timeout_s = config.timeout_s > 0.0 ? config.timeout_s : kDefaultPublishTimeoutS;
  const auto timeout_ns = static_cast<int64_t>(timeout_s * 1e9);
  const int wait_readers = config.wait_readers >= 0 ? config.wait_readers : (config.repeat == 1 ? 1 : 0);
  if (wait_readers > 0 && !writer.WaitForReaders(wait_readers, timeout_ns)) {
    err << "tvmpc_probe: timeout: " << writer.matched_readers() << " of " << wait_readers
        << " readers matched on " << name << " within " << timeout_s << " s\n";
    return 1;
  }
  const auto period_s = config.rate_hz > 0.0 ? 1.0 / config.rate_hz : 0.0;
  for (int i = 0; i < config.repeat && !shutdown.requested(); ++i) {
    if (!writer.Write(sample)) {
      err << "tvmpc_probe: write to " << name << " failed\n";
      return 1;
    }
    if (i + 1 < config.repeat) shutdown.SleepFor(period_s);
  }
  if (!writer.WaitForAcks(timeout_ns)) {
    err << "tvmpc_probe: timeout: readers of " << name << " did not acknowledge within "
        << timeout_s << " s\n";
    return 1;
  }
  return 0;
}

}  // namespace

int RunSubscribe(const dds::Participant& participant, const ProbeConfig& config,
                 const service::ShutdownSignal& shutdown, std::ostream& out, std::ostream& err) {
  int rc = 2;
  const bool known = msg::DispatchTopic(config.topic, [&](auto tag) {
    rc = Subscribe<typename decltype(tag)::type>(participant, config, shutdown, out, err);
  });
  if (!known) err << "tvmpc_probe: error: unknown topic '" << config.topic << "'\n";
  return rc;
}

int RunPublish(const dds::Participant& participant, const ProbeConfig& config,
               const service::ShutdownSignal& shutdown, std::ostream& err) {
  int rc = 2;
  const bool known = msg::DispatchTopic(config.publish_topic, [&](auto tag) {
    rc = Publish<typename decltype(tag)::type>(participant, config, shutdown, err);
  });
  if (!known) err << "tvmpc_probe: error: unknown topic '" << config.publish_topic << "'\n";
  return rc;
}

}  // namespace tvmpc::probe
