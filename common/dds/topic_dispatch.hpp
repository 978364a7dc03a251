#pragma once
// Maps a topic suffix ("low_state", "sim/ground_truth", ...) to its message type at run time,
// for generic tools (probe, recorder).

#include <array>
#include <string_view>

#include "common/dds/messages.hpp"

namespace tvmpc::msg {

template <typename T>
struct TypeTag {
  using type = T;
};

inline constexpr std::array<const char*, 10> kAllTopics{
    topic::kLowState, topic::kLowCmd, topic::kBodyState, topic::kMpcPlan, topic::kHighCmd,
    topic::kTerrain, topic::kGroundTruth, topic::kDiagnostics, topic::kSimControl, topic::kEstop};

// Calls f(TypeTag<T>{}) with the message type of the topic; returns false if the suffix names
// no tvmpc topic.
template <typename F>
bool DispatchTopic(std::string_view suffix, F&& f) {
  auto try_one = [&](auto tag) {
    using T = typename decltype(tag)::type;
    if (suffix != MessageTraits<T>::kTopic) return false;
    f(tag);
    return true;
  };
  return try_one(TypeTag<LowState>{}) || try_one(TypeTag<LowCmd>{}) ||
         try_one(TypeTag<BodyState>{}) || try_one(TypeTag<MpcPlan>{}) ||
         try_one(TypeTag<HighCmd>{}) || try_one(TypeTag<Terrain>{}) ||
         try_one(TypeTag<GroundTruth>{}) || try_one(TypeTag<Diagnostics>{}) ||
         try_one(TypeTag<SimControl>{}) || try_one(TypeTag<Estop>{});
}

}  // namespace tvmpc::msg
