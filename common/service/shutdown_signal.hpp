#pragma once
// SIGINT/SIGTERM -> a flag the service loop polls. The handler only stores to a lock-free
// atomic (async-signal-safe). The flag is process-wide by nature (signals are), so every
// ShutdownSignal object observes the same state.

namespace tvmpc::service {

class ShutdownSignal {
 public:
  // Installs the handlers for SIGINT and SIGTERM (idempotent). Throws std::runtime_error if
  // sigaction fails.
  ShutdownSignal();

  // True once SIGINT/SIGTERM arrived or Request() was called.
  bool requested() const;
  // The signal that requested shutdown (0 if none or requested programmatically).
  int signal_number() const;
  // Requests shutdown from code (e.g. a fatal error in the loop, or a test).
  void Request();
  // Sleeps up to timeout_s in short slices; returns early (true) if shutdown is requested.
  bool SleepFor(double timeout_s) const;
};

}  // namespace tvmpc::service
