#pragma once
// The run summary as JSON (the file written by `tvmpc_commander --summary PATH`). Keys are
// documented in docs/usage.md ("Run summary"); values are SI, times of services in µs.
#include <string>

#include <nlohmann/json.hpp>

#include "services/commander/run_metrics.hpp"

namespace tvmpc::commander {

nlohmann::ordered_json SummaryToJson(const RunSummary& summary, const std::string& scenario_file);

// Writes the JSON (indented) to path, via a temporary file renamed into place so a reader never
// sees half a file. Throws std::runtime_error naming the path on failure.
void WriteSummaryFile(const nlohmann::ordered_json& summary, const std::string& path);

}  // namespace tvmpc::commander
