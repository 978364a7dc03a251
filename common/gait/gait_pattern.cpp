#include "common/gait/gait_pattern.hpp"

#include <stdexcept>

namespace tvmpc::gait {

namespace {
long long PositiveMod(long long a, long long b) {
  const long long r = a % b;
  return r < 0 ? r + b : r;
}

GaitPattern Pattern(std::array<int, kNumLegs> offsets, std::array<int, kNumLegs> durations) {
  GaitPattern p;
  p.segments = 10;
  p.offsets = offsets;
  p.durations = durations;
  return p;
}
}  // namespace

bool GaitPattern::IsConstant() const {
  for (int d : durations) {
    if (d != 0 && d != segments) return false;
  }
  return true;
}

bool GaitPattern::InStance(int leg, long long segment_index) const {
  const auto i = static_cast<size_t>(leg);
  return PositiveMod(segment_index - offsets[i], segments) < durations[i];
}

GaitPattern MakeGaitPattern(GaitType type) {
  switch (type) {
    case GaitType::kStand:
      return AllStancePattern(10);
    case GaitType::kTrot:
      return Pattern({0, 5, 5, 0}, {5, 5, 5, 5});
    case GaitType::kBound:
      return Pattern({5, 5, 0, 0}, {4, 4, 4, 4});
    case GaitType::kPronk:
      return Pattern({0, 0, 0, 0}, {4, 4, 4, 4});
    case GaitType::kPace:
      return Pattern({5, 0, 5, 0}, {5, 5, 5, 5});
    case GaitType::kWalk:
      return Pattern({0, 3, 5, 8}, {5, 5, 5, 5});
    case GaitType::kGallop:
      return Pattern({0, 2, 7, 9}, {4, 4, 4, 4});
  }
  return AllStancePattern(10);
}

GaitPattern AllStancePattern(int segments) {
  GaitPattern p;
  p.segments = segments;
  p.offsets = {0, 0, 0, 0};
  p.durations = {segments, segments, segments, segments};
  return p;
}

GaitPattern AllSwingPattern(int segments) {
  GaitPattern p;
  p.segments = segments;
  p.offsets = {0, 0, 0, 0};
  p.durations = {0, 0, 0, 0};
  return p;
}

void ValidateGaitPattern(const GaitPattern& pattern) {
  if (pattern.segments < 1) {
    throw std::invalid_argument("gait pattern: segments must be >= 1, got " + std::to_string(pattern.segments));
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int o = pattern.offsets[static_cast<size_t>(leg)];
    const int d = pattern.durations[static_cast<size_t>(leg)];
    if (o < 0 || o >= pattern.segments) {
      throw std::invalid_argument("gait pattern: offsets[" + std::to_string(leg) + "] = " + std::to_string(o) +
                                  ", expected 0.." + std::to_string(pattern.segments - 1));
    }
    if (d < 0 || d > pattern.segments) {
      throw std::invalid_argument("gait pattern: durations[" + std::to_string(leg) + "] = " + std::to_string(d) +
                                  ", expected 0.." + std::to_string(pattern.segments));
    }
  }
}

const char* ToString(GaitType type) {
  switch (type) {
    case GaitType::kStand: return "stand";
    case GaitType::kTrot: return "trot";
    case GaitType::kBound: return "bound";
    case GaitType::kPronk: return "pronk";
    case GaitType::kPace: return "pace";
    case GaitType::kWalk: return "walk";
    case GaitType::kGallop: return "gallop";
  }
  return "unknown";
}

const std::vector<std::pair<std::string, GaitType>>& GaitNameChoices() {
  static const std::vector<std::pair<std::string, GaitType>> kChoices = {
      {"stand", GaitType::kStand}, {"trot", GaitType::kTrot}, {"bound", GaitType::kBound},
      {"pronk", GaitType::kPronk}, {"pace", GaitType::kPace}, {"walk", GaitType::kWalk},
      {"gallop", GaitType::kGallop}};
  return kChoices;
}

}  // namespace tvmpc::gait
