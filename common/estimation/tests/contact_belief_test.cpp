#include "common/estimation/contact_belief.hpp"

#include <gtest/gtest.h>

namespace tvmpc::estimation {
namespace {

TEST(ContactBelief, RampedStanceTrustAndSwing) {
  EXPECT_DOUBLE_EQ(StanceTrust(0.0, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(StanceTrust(0.1, 0.2), 0.5);
  EXPECT_DOUBLE_EQ(StanceTrust(0.5, 0.2), 1.0);
  EXPECT_NEAR(StanceTrust(0.95, 0.2), 0.25, 1e-12);
  GaitTiming timing;
  // Leg 0: stance, half way (0.13 s stance). Leg 1: swing about to end. Leg 2: permanent stance.
  // Leg 3: stance about to end.
  timing.stance_duration_s = {0.13, 0.13, 0.0, 0.13};
  timing.swing_duration_s = {0.13, 0.13, 0.0, 0.13};
  timing.phase = {0.5, 0.9, 0.0, 0.95};
  timing.in_swing = {false, true, false, false};
  auto t = ContactTrust(timing, 0.0, 0.2);
  EXPECT_DOUBLE_EQ(t[0], 1.0);
  EXPECT_DOUBLE_EQ(t[1], 0.0);
  EXPECT_DOUBLE_EQ(t[2], 1.0);
  EXPECT_NEAR(t[3], 0.25, 1e-12);
  // 0.026 s later: leg 1 touched down (phase 0.013/0.13 = 0.1 → trust 0.5); leg 3 lifted off.
  t = ContactTrust(timing, 0.026, 0.2);
  EXPECT_NEAR(t[1], 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(t[3], 0.0);
  EXPECT_DOUBLE_EQ(t[0], 1.0);
}

}  // namespace
}  // namespace tvmpc::estimation
