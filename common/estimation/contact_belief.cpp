#include "common/estimation/contact_belief.hpp"

#include <algorithm>

namespace tvmpc::estimation {

double StanceTrust(double s, double ramp_fraction) {
  s = std::clamp(s, 0.0, 1.0);
  if (ramp_fraction <= 0.0) return 1.0;
  if (s < ramp_fraction) return s / ramp_fraction;
  if (s > 1.0 - ramp_fraction) return (1.0 - s) / ramp_fraction;
  return 1.0;
}

std::array<double, kNumLegs> ContactTrust(const GaitTiming& timing, double elapsed_s,
                                          double ramp_fraction) {
  std::array<double, kNumLegs> trust{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double t_stance = timing.stance_duration_s[leg];
    const double t_swing = timing.swing_duration_s[leg];
    if (!timing.in_swing[leg]) {
      if (t_stance <= 0.0) {  // permanent stance
        trust[leg] = 1.0;
        continue;
      }
      const double t = timing.phase[leg] * t_stance + elapsed_s;
      trust[leg] = t < t_stance ? StanceTrust(t / t_stance, ramp_fraction) : 0.0;
    } else {
      const double t = timing.phase[leg] * t_swing + elapsed_s;
      if (t < t_swing || t_stance <= 0.0) {
        trust[leg] = t < t_swing ? 0.0 : 1.0;
      } else {
        const double s = (t - t_swing) / t_stance;
        trust[leg] = s < 1.0 ? StanceTrust(s, ramp_fraction) : 0.0;
      }
    }
  }
  return trust;
}

}  // namespace tvmpc::estimation
