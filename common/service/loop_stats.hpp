#pragma once
// Loop-time statistics over a reporting window (e.g. one heartbeat period).
// Record()/Snapshot() never allocate or throw.

#include <cstdint>

namespace tvmpc::service {

struct LoopStatsSnapshot {
  double rate_hz = 0.0;      // loops per second over the window
  double mean_us = 0.0;      // mean loop body time [us]
  double max_us = 0.0;       // max loop body time [us]
  uint64_t samples = 0;      // loops in the window
  uint64_t overruns = 0;     // total since construction
};

class LoopStats {
 public:
  // budget_us > 0: a loop taking longer counts as an overrun automatically.
  explicit LoopStats(double budget_us = 0.0) : budget_us_(budget_us) {}

  // One loop body took `loop_time_us`.
  void Record(double loop_time_us) {
    ++samples_;
    sum_us_ += loop_time_us;
    if (loop_time_us > max_us_) max_us_ = loop_time_us;
    if (budget_us_ > 0.0 && loop_time_us > budget_us_) ++overruns_;
  }
  void CountOverrun() { ++overruns_; }

  // Statistics since the previous Snapshot (or construction) at monotonic time now_ns; starts a
  // new window.
  LoopStatsSnapshot Snapshot(int64_t now_ns);

  uint64_t overruns() const { return overruns_; }

 private:
  double budget_us_;
  int64_t window_start_ns_ = -1;
  uint64_t samples_ = 0;
  double sum_us_ = 0.0;
  double max_us_ = 0.0;
  uint64_t overruns_ = 0;
};

}  // namespace tvmpc::service
