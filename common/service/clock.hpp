#pragma once
// Time sources for service loops. Both never throw or allocate.

#include <cstdint>
#include <ctime>

namespace tvmpc::service {

// Monotonic time [ns] (CLOCK_MONOTONIC): for loop timing and timeouts.
inline int64_t MonotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// Wall-clock time [ns since the Unix epoch] (CLOCK_REALTIME): for stamps other hosts read.
inline int64_t WallNs() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace tvmpc::service
