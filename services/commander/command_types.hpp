#pragma once
// The enumerations the commander works with, as plain C++ (no DDS types in the core). Values and
// names equal those of tvmpc::msg (common/dds/messages.hpp: the wire values of HighCmd_,
// Terrain_, Diagnostics_, MpcPlan_); commander_messages.cpp checks that at compile time.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tvmpc::commander {

enum class Mode : uint8_t { kPassive = 0, kStandUp, kBalance, kLocomotion, kLeap, kRecoveryStand, kDamping, kLieDown };
enum class Gait : uint8_t { kStand = 0, kTrot, kBound, kPronk, kPace, kWalk, kGallop };
enum class TerrainMode : uint8_t { kFlat = 0, kKnownPlane, kEstimatedPlane, kVValley };
enum class TerrainKind : uint8_t { kFlat = 0, kSlope, kV, kSteps, kLeap };
enum class Lifecycle : uint8_t { kStarting = 0, kInactive, kActive, kDegraded, kError, kStopping };
enum class PlannerKind : uint8_t { kTvMpc = 0, kConvexMpc };

template <typename E>
struct Names;
template <> struct Names<Mode> {
  static constexpr std::array<const char*, 8> kNames{"passive", "stand_up", "balance", "locomotion",
                                                     "leap", "recovery_stand", "damping", "lie_down"};
};
template <> struct Names<Gait> {
  static constexpr std::array<const char*, 7> kNames{"stand", "trot", "bound", "pronk", "pace", "walk", "gallop"};
};
template <> struct Names<TerrainMode> {
  static constexpr std::array<const char*, 4> kNames{"flat", "known_plane", "estimated_plane", "v_valley"};
};
template <> struct Names<TerrainKind> {
  static constexpr std::array<const char*, 5> kNames{"flat", "slope", "v", "steps", "leap"};
};
template <> struct Names<Lifecycle> {
  static constexpr std::array<const char*, 6> kNames{"starting", "inactive", "active", "degraded", "error", "stopping"};
};
template <> struct Names<PlannerKind> {
  static constexpr std::array<const char*, 2> kNames{"tv_mpc", "convex_mpc"};
};

// Snake-case name of a value ("invalid" if out of range).
template <typename E>
constexpr const char* Name(E value) {
  const auto i = static_cast<std::size_t>(value);
  return i < Names<E>::kNames.size() ? Names<E>::kNames[i] : "invalid";
}

// Converts a raw value; false (and *out untouched) if out of range.
template <typename E>
constexpr bool FromRaw(uint64_t raw, E* out) {
  if (raw >= Names<E>::kNames.size()) return false;
  *out = static_cast<E>(raw);
  return true;
}

// (name, value) pairs for config::Node::GetEnum.
template <typename E>
std::vector<std::pair<std::string, E>> Choices() {
  std::vector<std::pair<std::string, E>> out;
  for (std::size_t i = 0; i < Names<E>::kNames.size(); ++i) out.emplace_back(Names<E>::kNames[i], static_cast<E>(i));
  return out;
}

}  // namespace tvmpc::commander
