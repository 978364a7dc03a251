#pragma once
// The recorder's log format (docs/usage.md, "Recording"): JSON lines, UTF-8, one object per line.
//   line 1 (header): {"format": "tvmpc-log", "version": 1, "robot": "mc", "domain": 7,
//                     "start_wall_ns": 1797..., "topics": ["low_state", ...]}
//   then one line per received sample, in receive order:
//     {"t": 0.0123, "topic": "low_state", "data": {...}}
//   t = receive time [s] since the recorder started (monotonic clock); topic = the suffix after
//   rt/<robot>/; data = the sample as the dds JSON codec writes it (common/dds/json_codec.hpp:
//   every field, IDL order, NaN as null), so that it parses back into the exact message.
// Pure functions, no DDS handles. Parsing throws LogFormatError naming the line number.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace tvmpc::recorder {

inline constexpr const char* kLogFormat = "tvmpc-log";
inline constexpr int kLogVersion = 1;

class LogFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LogHeader {
  std::string robot = "mc";
  uint32_t domain = 0;
  int64_t start_wall_ns = 0;
  std::vector<std::string> topics;
};

struct LogRecord {
  double t_s = 0.0;
  std::string topic;
  nlohmann::ordered_json data;
};

std::string HeaderLine(const LogHeader& header);
// One record line (no newline) from an already encoded sample JSON text (ToJsonLine output).
std::string RecordLine(double t_s, std::string_view topic, std::string_view sample_json);

// Parse the header (line 1) / a record line. line_number is used in error messages.
LogHeader ParseHeader(std::string_view line, int line_number = 1);
LogRecord ParseRecord(std::string_view line, int line_number);

}  // namespace tvmpc::recorder
