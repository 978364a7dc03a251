#pragma once
// Structured logging to stderr: one line per event,
//   2026-12-13T02:55:14.123Z wbc INFO started domain=3 robot=mc
// (UTC time, service, level, message, key=value fields; values with spaces are quoted).
// Each line is written with a single write(2), so lines of concurrent processes do not mix.
// Formatting allocates: log on events and state changes, not on every real-time tick.

#include <initializer_list>
#include <string>
#include <string_view>

namespace tvmpc::service {

enum class LogLevel { kDebug = 0, kInfo, kWarn, kError };

// Parses "debug", "info", "warn", "error"; returns false for anything else.
bool ParseLogLevel(std::string_view text, LogLevel* out);
const char* LogLevelName(LogLevel level);

// One key=value field of a log line.
struct LogField {
  LogField(std::string_view k, std::string_view v) : key(k), value(v) {}
  LogField(std::string_view k, const char* v) : key(k), value(v) {}
  LogField(std::string_view k, const std::string& v) : key(k), value(v) {}
  LogField(std::string_view k, double v);
  LogField(std::string_view k, long long v) : key(k), value(std::to_string(v)) {}
  LogField(std::string_view k, unsigned long long v) : key(k), value(std::to_string(v)) {}
  LogField(std::string_view k, int v) : key(k), value(std::to_string(v)) {}
  LogField(std::string_view k, unsigned v) : key(k), value(std::to_string(v)) {}
  LogField(std::string_view k, long v) : key(k), value(std::to_string(v)) {}
  LogField(std::string_view k, unsigned long v) : key(k), value(std::to_string(v)) {}
  LogField(std::string_view k, bool v) : key(k), value(v ? "true" : "false") {}
  std::string_view key;
  std::string value;
};

class Logger {
 public:
  Logger(std::string service, LogLevel min_level) : service_(std::move(service)), min_(min_level) {}

  void Log(LogLevel level, std::string_view message, std::initializer_list<LogField> fields = {}) const;
  void Debug(std::string_view m, std::initializer_list<LogField> f = {}) const { Log(LogLevel::kDebug, m, f); }
  void Info(std::string_view m, std::initializer_list<LogField> f = {}) const { Log(LogLevel::kInfo, m, f); }
  void Warn(std::string_view m, std::initializer_list<LogField> f = {}) const { Log(LogLevel::kWarn, m, f); }
  void Error(std::string_view m, std::initializer_list<LogField> f = {}) const { Log(LogLevel::kError, m, f); }

  // The line Log would write (without the trailing newline); for tests.
  std::string Format(LogLevel level, std::string_view message,
                     std::initializer_list<LogField> fields, long long wall_ns) const;

  bool enabled(LogLevel level) const { return level >= min_; }
  const std::string& service() const { return service_; }

 private:
  std::string service_;
  LogLevel min_;
};

}  // namespace tvmpc::service
