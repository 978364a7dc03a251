#pragma once
// JSON form of every message type, used by tvmpc_probe, Python test harnesses and the launcher.
// One JSON object per sample; nested structs are objects, arrays are arrays, bounded strings are
// strings, keys in IDL order, all numbers exact (doubles printed with round-trip precision). NaN/inf doubles are
// written as null (JSON has no NaN) and null reads back as NaN.
// Tools only: these functions allocate.

#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "common/dds/messages.hpp"

namespace tvmpc::msg {

// Thrown by FromJson: names the field path and the problem, e.g.
// "motors[2].kp: expected a number, got string".
class JsonCodecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

#define TVMPC_DECLARE_JSON(Type)                      \
  nlohmann::ordered_json ToJson(const Type& message); \
  void FromJson(const nlohmann::ordered_json& json, Type* out);
TVMPC_DECLARE_JSON(LowState)
TVMPC_DECLARE_JSON(LowCmd)
TVMPC_DECLARE_JSON(BodyState)
TVMPC_DECLARE_JSON(MpcPlan)
TVMPC_DECLARE_JSON(HighCmd)
TVMPC_DECLARE_JSON(Terrain)
TVMPC_DECLARE_JSON(GroundTruth)
TVMPC_DECLARE_JSON(Diagnostics)
TVMPC_DECLARE_JSON(SimControl)
TVMPC_DECLARE_JSON(Estop)
#undef TVMPC_DECLARE_JSON

// FromJson semantics: *out is first zeroed; keys not given stay 0 (empty for strings); unknown
// keys, wrong types, wrong array lengths, integers out of range and over-long strings throw
// JsonCodecError naming the path.

// One compact line (no newline) / parse of a text document; parse errors throw JsonCodecError.
template <typename M>
std::string ToJsonLine(const M& message);
template <typename M>
void FromJsonText(std::string_view text, M* out);

}  // namespace tvmpc::msg
