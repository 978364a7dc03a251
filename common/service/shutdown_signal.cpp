#include "common/service/shutdown_signal.hpp"

#include <signal.h>
#include <time.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <string>

namespace tvmpc::service {
namespace {

// Signal handlers cannot carry context: the one piece of process-wide state, by necessity.
std::atomic<int> g_shutdown_signal{0};   // signal number, or -1 for Request()
static_assert(std::atomic<int>::is_always_lock_free, "signal flag must be lock-free");

extern "C" void HandleShutdownSignal(int signal_number) {
  g_shutdown_signal.store(signal_number, std::memory_order_relaxed);
}

}  // namespace

ShutdownSignal::ShutdownSignal() {
  struct sigaction action {};
  action.sa_handler = &HandleShutdownSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR so loops notice quickly
  for (int sig : {SIGINT, SIGTERM}) {
    if (sigaction(sig, &action, nullptr) != 0) {
      throw std::runtime_error(std::string("ShutdownSignal: sigaction(") + strsignal(sig) +
                               ") failed: " + std::strerror(errno));
    }
  }
}

bool ShutdownSignal::requested() const {
  return g_shutdown_signal.load(std::memory_order_relaxed) != 0;
}

int ShutdownSignal::signal_number() const {
  const int value = g_shutdown_signal.load(std::memory_order_relaxed);
  return value > 0 ? value : 0;
}

void ShutdownSignal::Request() { g_shutdown_signal.store(-1, std::memory_order_relaxed); }

bool ShutdownSignal::SleepFor(double timeout_s) const {
  constexpr long kSliceNs = 10'000'000;  // 10 ms
  long remaining_ns = static_cast<long>(timeout_s * 1e9);
  while (remaining_ns > 0) {
    if (requested()) return true;
    const long slice = remaining_ns < kSliceNs ? remaining_ns : kSliceNs;
    timespec ts{0, slice};
    nanosleep(&ts, nullptr);
    remaining_ns -= slice;
  }
  return requested();
}

}  // namespace tvmpc::service
