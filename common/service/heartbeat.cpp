#include "common/service/heartbeat.hpp"

#include <unistd.h>

#include <stdexcept>

#include "common/dds/qos.hpp"
#include "common/service/clock.hpp"

namespace tvmpc::service {

Heartbeat::Heartbeat(const dds::Participant& participant, const std::string& robot,
                     const std::string& service_name, double period_s, double loop_budget_us)
    : topic_(participant, msg::TopicName(robot, msg::topic::kDiagnostics)),
      writer_(participant, topic_, dds::TopicQos(msg::topic::kDiagnostics, false, true)),
      stats_(loop_budget_us),
      period_ns_(static_cast<int64_t>(period_s * 1e9)) {
  if (!(period_s > 0.0)) {
    throw std::invalid_argument("Heartbeat: period_s must be > 0, got " + std::to_string(period_s));
  }
  msg::CopyBounded(service_name, diag_.service_name);
  diag_.pid = static_cast<int32_t>(getpid());
  diag_.lifecycle_state = msg::ToU8(msg::Lifecycle::kStarting);
  const int64_t now = MonotonicNs();
  stats_.Snapshot(now);  // starts the first statistics window
  next_publish_ns_ = now + period_ns_;
}

bool Heartbeat::Update() {
  if (MonotonicNs() < next_publish_ns_) return false;
  return PublishNow();
}

bool Heartbeat::PublishNow() {
  const int64_t now = MonotonicNs();
  const LoopStatsSnapshot snapshot = stats_.Snapshot(now);
  diag_.stamp_ns = static_cast<uint64_t>(WallNs());
  diag_.loop_rate_hz = snapshot.rate_hz;
  diag_.loop_time_mean_us = snapshot.mean_us;
  diag_.loop_time_max_us = snapshot.max_us;
  diag_.overruns = snapshot.overruns;
  next_publish_ns_ = now + period_ns_;
  return writer_.Write(diag_);
}

}  // namespace tvmpc::service
