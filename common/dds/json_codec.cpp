#include "common/dds/json_codec.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "common/dds/message_fields.hpp"

namespace tvmpc::msg {
namespace {

using json = nlohmann::ordered_json;  // keys in IDL order

[[noreturn]] void Fail(const std::string& path, const std::string& problem) {
  throw JsonCodecError((path.empty() ? std::string("<message>") : path) + ": " + problem);
}

std::string Join(const std::string& path, const char* name) {
  return path.empty() ? std::string(name) : path + "." + name;
}

template <typename T>
json Encode(const T& field) {
  if constexpr (kIsStringField<T>) {
    return json(std::string(field));
  } else if constexpr (std::is_floating_point_v<T>) {
    return std::isfinite(field) ? json(field) : json(nullptr);
  } else if constexpr (std::is_arithmetic_v<T>) {
    if constexpr (std::is_signed_v<T>) return json(static_cast<int64_t>(field));
    else return json(static_cast<uint64_t>(field));
  } else if constexpr (std::is_array_v<T>) {
    json array = json::array();
    for (const auto& element : field) array.push_back(Encode(element));
    return array;
  } else {
    json object = json::object();
    VisitFields(field, [&](const char* name, const auto& sub) { object[name] = Encode(sub); });
    return object;
  }
}

template <typename T>
void DecodeInteger(const json& j, const std::string& path, T* out) {
  if (!j.is_number_integer()) Fail(path, std::string("expected an integer, got ") + j.type_name());
  if (j.is_number_unsigned()) {
    const uint64_t value = j.get<uint64_t>();
    if (value > static_cast<uint64_t>(std::numeric_limits<T>::max())) {
      Fail(path, "integer " + std::to_string(value) + " out of range");
    }
    *out = static_cast<T>(value);
  } else {
    const int64_t value = j.get<int64_t>();
    bool in_range = false;
    if constexpr (std::is_unsigned_v<T>) {
      in_range = value >= 0 &&
                 static_cast<uint64_t>(value) <= static_cast<uint64_t>(std::numeric_limits<T>::max());
    } else {
      in_range = value >= static_cast<int64_t>(std::numeric_limits<T>::min()) &&
                 value <= static_cast<int64_t>(std::numeric_limits<T>::max());
    }
    if (!in_range) {
      Fail(path, "integer " + std::to_string(value) + " out of range");
    }
    *out = static_cast<T>(value);
  }
}

template <typename T>
void Decode(const json& j, const std::string& path, T* out) {
  if constexpr (kIsStringField<T>) {
    if (!j.is_string()) Fail(path, std::string("expected a string, got ") + j.type_name());
    const std::string& text = j.get_ref<const std::string&>();
    if (text.size() >= std::extent_v<T>) {
      Fail(path, "string of " + std::to_string(text.size()) + " characters exceeds the bound " +
                     std::to_string(std::extent_v<T> - 1));
    }
    CopyBounded(text, *out);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (j.is_null()) {
      *out = std::numeric_limits<T>::quiet_NaN();
    } else if (j.is_number()) {
      *out = j.get<T>();
    } else {
      Fail(path, std::string("expected a number, got ") + j.type_name());
    }
  } else if constexpr (std::is_arithmetic_v<T>) {
    DecodeInteger(j, path, out);
  } else if constexpr (std::is_array_v<T>) {
    constexpr size_t kSize = std::extent_v<T>;
    if (!j.is_array() || j.size() != kSize) {
      Fail(path, "expected an array of " + std::to_string(kSize) + " elements, got " +
                     (j.is_array() ? std::to_string(j.size()) + " elements" : j.type_name()));
    }
    for (size_t i = 0; i < kSize; ++i) Decode(j[i], path + "[" + std::to_string(i) + "]", &(*out)[i]);
  } else {
    if (!j.is_object()) Fail(path, std::string("expected an object, got ") + j.type_name());
    size_t known = 0;
    VisitFields(*out, [&](const char* name, auto& sub) {
      const auto it = j.find(name);
      if (it == j.end()) return;
      ++known;
      Decode(*it, Join(path, name), &sub);
    });
    if (known != j.size()) {
      for (const auto& item : j.items()) {
        bool found = false;
        VisitFields(*out, [&](const char* name, const auto&) { found = found || item.key() == name; });
        if (!found) Fail(Join(path, item.key().c_str()), "unknown field");
      }
    }
  }
}

}  // namespace

#define TVMPC_DEFINE_JSON(Type)                                                     \
  nlohmann::ordered_json ToJson(const Type& message) { return Encode(message); }   \
  void FromJson(const nlohmann::ordered_json& json, Type* out) {                    \
    *out = Type{};                                                                  \
    Decode(json, "", out);                                                          \
  }                                                                                 \
  template <>                                                                       \
  std::string ToJsonLine<Type>(const Type& message) {                               \
    return Encode(message).dump();                                                  \
  }                                                                                 \
  template <>                                                                       \
  void FromJsonText<Type>(std::string_view text, Type* out) {                       \
    json parsed = json::parse(text.begin(), text.end(), nullptr, false);            \
    if (parsed.is_discarded()) throw JsonCodecError("<message>: invalid JSON text"); \
    FromJson(parsed, out);                                                          \
  }
TVMPC_DEFINE_JSON(LowState)
TVMPC_DEFINE_JSON(LowCmd)
TVMPC_DEFINE_JSON(BodyState)
TVMPC_DEFINE_JSON(MpcPlan)
TVMPC_DEFINE_JSON(HighCmd)
TVMPC_DEFINE_JSON(Terrain)
TVMPC_DEFINE_JSON(GroundTruth)
TVMPC_DEFINE_JSON(Diagnostics)
TVMPC_DEFINE_JSON(SimControl)
TVMPC_DEFINE_JSON(Estop)
#undef TVMPC_DEFINE_JSON

}  // namespace tvmpc::msg
