#pragma once
// Contact belief per leg from the planner's swing timing (the robot has no foot sensors), with
// MIT's ramped trust: a stance leg is trusted linearly more over the first `ramp_fraction` of its
// stance and less over the last `ramp_fraction` (0.2 in MIT's estimator). Allocation-free.
#include <array>

namespace tvmpc::estimation {

inline constexpr int kNumLegs = 4;

// The planner's timing at the tick its plan was computed for (MpcPlan_.swing).
struct GaitTiming {
  std::array<double, kNumLegs> phase{};            // 0..1 within the current stance or swing
  std::array<double, kNumLegs> swing_duration_s{};
  std::array<double, kNumLegs> stance_duration_s{};  // 0 = permanent stance (standing)
  std::array<bool, kNumLegs> in_swing{};
};

// Trust 0..1 per leg `elapsed_s` after the timing was valid. Stance → ramp, swing → 0; the timing
// is advanced by elapsed_s through at most one stance/swing switch.
std::array<double, kNumLegs> ContactTrust(const GaitTiming& timing, double elapsed_s,
                                          double ramp_fraction);

// Ramp of a stance phase s in [0,1].
double StanceTrust(double stance_phase, double ramp_fraction);

}  // namespace tvmpc::estimation
