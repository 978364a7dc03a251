#include "services/recorder/log_format.hpp"

#include <cstdio>

namespace tvmpc::recorder {

namespace {

[[noreturn]] void Fail(int line_number, const std::string& what) {
  throw LogFormatError("log line " + std::to_string(line_number) + ": " + what);
}

nlohmann::ordered_json ParseObject(std::string_view line, int line_number) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(line.begin(), line.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) Fail(line_number, "not a JSON object");
  return j;
}

}  // namespace

std::string HeaderLine(const LogHeader& header) {
  nlohmann::ordered_json j;
  j["format"] = kLogFormat;
  j["version"] = kLogVersion;
  j["robot"] = header.robot;
  j["domain"] = header.domain;
  j["start_wall_ns"] = header.start_wall_ns;
  j["topics"] = header.topics;
  return j.dump();
}

std::string RecordLine(double t_s, std::string_view topic, std::string_view sample_json) {
  char t[32];
  std::snprintf(t, sizeof(t), "%.6f", t_s);
  std::string line;
  line.reserve(sample_json.size() + topic.size() + 48);
  line.append("{\"t\":").append(t).append(",\"topic\":\"").append(topic).append("\",\"data\":");
  line.append(sample_json).append("}");
  return line;
}

LogHeader ParseHeader(std::string_view line, int line_number) {
  const nlohmann::ordered_json j = ParseObject(line, line_number);
  if (j.value("format", "") != kLogFormat) Fail(line_number, "not a tvmpc log (format must be \"tvmpc-log\")");
  if (!j.contains("version") || j["version"] != kLogVersion) {
    Fail(line_number, "unsupported version (expected " + std::to_string(kLogVersion) + ")");
  }
  LogHeader h;
  try {
    h.robot = j.at("robot").get<std::string>();
    h.domain = j.at("domain").get<uint32_t>();
    h.start_wall_ns = j.at("start_wall_ns").get<int64_t>();
    h.topics = j.at("topics").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    Fail(line_number, std::string("bad header: ") + e.what());
  }
  return h;
}

LogRecord ParseRecord(std::string_view line, int line_number) {
  nlohmann::ordered_json j = ParseObject(line, line_number);
  LogRecord r;
  if (!j.contains("t") || !j["t"].is_number()) Fail(line_number, "missing number \"t\"");
  if (!j.contains("topic") || !j["topic"].is_string()) Fail(line_number, "missing string \"topic\"");
  if (!j.contains("data") || !j["data"].is_object()) Fail(line_number, "missing object \"data\"");
  r.t_s = j["t"].get<double>();
  r.topic = j["topic"].get<std::string>();
  r.data = std::move(j["data"]);
  return r;
}

}  // namespace tvmpc::recorder
