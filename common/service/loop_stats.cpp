#include "common/service/loop_stats.hpp"

namespace tvmpc::service {

LoopStatsSnapshot LoopStats::Snapshot(int64_t now_ns) {
  LoopStatsSnapshot out;
  out.samples = samples_;
  out.overruns = overruns_;
  out.max_us = max_us_;
  out.mean_us = samples_ > 0 ? sum_us_ / static_cast<double>(samples_) : 0.0;
  if (window_start_ns_ >= 0 && now_ns > window_start_ns_) {
    out.rate_hz = static_cast<double>(samples_) * 1e9 / static_cast<double>(now_ns - window_start_ns_);
  }
  window_start_ns_ = now_ns;
  samples_ = 0;
  sum_us_ = 0.0;
  max_us_ = 0.0;
  return out;
}

}  // namespace tvmpc::service
