#pragma once
// Publishes the service's Diagnostics_ (lifecycle state, loop statistics, counters, last error)
// on rt/<robot>/diagnostics, by default every 0.5 s (2 Hz).
//
// Loop-driven: call Update() from the service loop at least every 100 ms (also while waiting
// for input, e.g. between WaitForData timeouts); it publishes when a period has elapsed.
// All per-loop calls (RecordLoopTime, CountOverrun, SetCounter, SetError, SetTick, Update) never
// allocate or throw. The launcher waits for the first heartbeat of each process.

#include <cstdint>
#include <string>
#include <string_view>

#include "common/dds/messages.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/writer.hpp"
#include "common/service/loop_stats.hpp"

namespace tvmpc::service {

class Heartbeat {
 public:
  // Throws DdsError if the topic/writer cannot be created, std::invalid_argument if period_s <= 0.
  Heartbeat(const dds::Participant& participant, const std::string& robot,
            const std::string& service_name, double period_s = 0.5, double loop_budget_us = 0.0);

  void SetState(msg::Lifecycle state) { diag_.lifecycle_state = msg::ToU8(state); }
  msg::Lifecycle state() const { return static_cast<msg::Lifecycle>(diag_.lifecycle_state); }
  void RecordLoopTime(double loop_time_us) { stats_.Record(loop_time_us); }
  void CountOverrun() { stats_.CountOverrun(); }
  void SetTick(uint64_t tick) { diag_.tick = tick; }
  // Counter i in 0..7 (meanings documented by each service); out-of-range i is ignored.
  void SetCounter(int i, int64_t value) {
    if (i >= 0 && i < 8) diag_.counters[i] = value;
  }
  // Last error text, truncated to 256 characters; empty clears it.
  void SetError(std::string_view text) { msg::CopyBounded(text, diag_.last_error); }

  // Publishes if a period has elapsed since the last publication. Returns true if it published.
  bool Update();
  // Publishes now (e.g. right after a state change). Returns false if the write failed.
  bool PublishNow();

  const msg::Diagnostics& last_published() const { return diag_; }
  int32_t matched_readers() const { return writer_.matched_readers(); }

 private:
  dds::Topic<msg::Diagnostics> topic_;
  dds::Writer<msg::Diagnostics> writer_;
  LoopStats stats_;
  msg::Diagnostics diag_{};
  int64_t period_ns_;
  int64_t next_publish_ns_ = 0;
};

}  // namespace tvmpc::service
