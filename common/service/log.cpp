#include "common/service/log.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>

#include "common/service/clock.hpp"

namespace tvmpc::service {
namespace {

void AppendValue(std::string* line, std::string_view value) {
  const bool quote = value.empty() || value.find_first_of(" \t\"=") != std::string_view::npos;
  if (!quote) {
    line->append(value);
    return;
  }
  line->push_back('"');
  for (char c : value) {
    if (c == '"' || c == '\\') line->push_back('\\');
    if (c == '\n') {
      line->append("\\n");
      continue;
    }
    line->push_back(c);
  }
  line->push_back('"');
}

}  // namespace

bool ParseLogLevel(std::string_view text, LogLevel* out) {
  for (LogLevel level : {LogLevel::kDebug, LogLevel::kInfo, LogLevel::kWarn, LogLevel::kError}) {
    std::string_view name = LogLevelName(level);
    if (text == name || (text == "warning" && level == LogLevel::kWarn)) {
      *out = level;
      return true;
    }
  }
  return false;
}

const char* LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kError: return "error";
  }
  return "invalid";
}

LogField::LogField(std::string_view k, double v) : key(k) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", v);
  value = buffer;
}

std::string Logger::Format(LogLevel level, std::string_view message,
                           std::initializer_list<LogField> fields, long long wall_ns) const {
  const time_t seconds = static_cast<time_t>(wall_ns / 1'000'000'000);
  const int millis = static_cast<int>((wall_ns / 1'000'000) % 1000);
  tm utc{};
  gmtime_r(&seconds, &utc);
  char stamp[80];
  std::snprintf(stamp, sizeof(stamp), "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, millis);
  static constexpr const char* kUpper[] = {"DEBUG", "INFO", "WARN", "ERROR"};
  std::string line = stamp;
  line.append(" ").append(service_).append(" ").append(kUpper[static_cast<int>(level)]);
  line.append(" ").append(message);
  for (const LogField& field : fields) {
    line.append(" ").append(field.key).append("=");
    AppendValue(&line, field.value);
  }
  return line;
}

void Logger::Log(LogLevel level, std::string_view message,
                 std::initializer_list<LogField> fields) const {
  if (!enabled(level)) return;
  std::string line = Format(level, message, fields, WallNs());
  line.push_back('\n');
  const ssize_t written = ::write(STDERR_FILENO, line.data(), line.size());
  (void)written;  // nothing sensible to do if stderr is gone
}

}  // namespace tvmpc::service
