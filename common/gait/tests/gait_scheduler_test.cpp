// Gait patterns, per-leg timing, horizon contact schedules, gait transitions and leaps.
#include <gtest/gtest.h>

#include <cmath>

#include "common/gait/gait_scheduler.hpp"

namespace tvmpc::gait {
namespace {

constexpr double kDt = 0.026;
constexpr double kTol = 1e-9;

// Contact of every leg at the middle of segment k.
std::array<bool, kNumLegs> ContactsInSegment(const GaitScheduler& s, int k, double t0 = 0.0) {
  std::array<bool, kNumLegs> c{};
  for (int leg = 0; leg < kNumLegs; ++leg) c[static_cast<size_t>(leg)] = s.InStance(leg, t0 + (k + 0.5) * kDt);
  return c;
}

struct TableCase {
  GaitType gait;
  std::array<int, 4> offsets;
  std::array<int, 4> durations;
};

TEST(GaitPattern, MitTablesMatchOffsetsAndDurations) {
  const TableCase cases[] = {{GaitType::kTrot, {0, 5, 5, 0}, {5, 5, 5, 5}},
                             {GaitType::kBound, {5, 5, 0, 0}, {4, 4, 4, 4}},
                             {GaitType::kPronk, {0, 0, 0, 0}, {4, 4, 4, 4}},
                             {GaitType::kPace, {5, 0, 5, 0}, {5, 5, 5, 5}},
                             {GaitType::kGallop, {0, 2, 7, 9}, {4, 4, 4, 4}},
                             {GaitType::kWalk, {0, 3, 5, 8}, {5, 5, 5, 5}}};
  for (const auto& c : cases) {
    GaitScheduler s(kDt, c.gait);
    for (int k = 0; k < 30; ++k) {
      const auto contact = ContactsInSegment(s, k);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const auto l = static_cast<size_t>(leg);
        const int progress = ((k % 10) - c.offsets[l] + 10) % 10;
        EXPECT_EQ(contact[l], progress < c.durations[l]) << ToString(c.gait) << " leg " << leg << " seg " << k;
      }
    }
  }
  GaitScheduler stand(kDt, GaitType::kStand);
  for (int k = 0; k < 20; ++k) {
    for (bool c : ContactsInSegment(stand, k)) EXPECT_TRUE(c);
  }
}

TEST(GaitPattern, ValidationNamesTheField) {
  GaitPattern p = MakeGaitPattern(GaitType::kTrot);
  p.durations[2] = 11;
  try {
    ValidateGaitPattern(p);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("durations[2]"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ValidateGaitPattern(MakeGaitPattern(GaitType::kGallop)));
}

TEST(GaitScheduler, TrotTimingPhaseAndRemaining) {
  GaitScheduler s(kDt, GaitType::kTrot);
  // 1.5 segments into the cycle: FR stance (segments 0..4), FL swing (0..4 in its progress 5..9).
  const double t = 1.5 * kDt;
  const LegTiming fr = s.Timing(0, t);
  EXPECT_TRUE(fr.in_stance);
  EXPECT_NEAR(fr.elapsed_s, 1.5 * kDt, kTol);
  EXPECT_NEAR(fr.remaining_s, 3.5 * kDt, kTol);
  EXPECT_NEAR(fr.phase, 0.3, kTol);
  EXPECT_NEAR(fr.stance_duration_s, 5 * kDt, kTol);
  EXPECT_NEAR(fr.swing_duration_s, 5 * kDt, kTol);
  const LegTiming fl = s.Timing(1, t);
  EXPECT_FALSE(fl.in_stance);
  EXPECT_NEAR(fl.remaining_s, 3.5 * kDt, kTol);
  EXPECT_NEAR(fl.swing_duration_s, 5 * kDt, kTol);
  // Gallop FL: stance segments 2..5, swing 6..1 (6 long).
  GaitScheduler g(kDt, GaitType::kGallop);
  const LegTiming gl = g.Timing(1, 7.0 * kDt);
  EXPECT_FALSE(gl.in_stance);
  EXPECT_NEAR(gl.elapsed_s, 1.0 * kDt, kTol);
  EXPECT_NEAR(gl.remaining_s, 5.0 * kDt, kTol);
  EXPECT_NEAR(gl.stance_duration_s, 4.0 * kDt, kTol);
  // Stand never ends.
  GaitScheduler st(kDt, GaitType::kStand);
  EXPECT_TRUE(std::isinf(st.Timing(2, 0.3).remaining_s));
  EXPECT_DOUBLE_EQ(st.Timing(2, 0.3).phase, 0.0);
}

TEST(GaitScheduler, TimingAtSegmentBoundaryBelongsToTheNewSegment) {
  GaitScheduler s(kDt, GaitType::kTrot);
  const LegTiming fr = s.Timing(0, 5 * kDt);  // exactly at FR lift-off
  EXPECT_FALSE(fr.in_stance);
  EXPECT_NEAR(fr.elapsed_s, 0.0, 1e-6);
  EXPECT_NEAR(fr.remaining_s, 5 * kDt, 1e-6);
}

// The contact schedule is a function of time: windows computed at successive MPC updates agree where they overlap,
// also across a gait change requested in between.
TEST(GaitScheduler, TransitionKeepsOverlappingWindowsConsistent) {
  GaitScheduler s(kDt, GaitType::kTrot);
  const int horizon = 10;
  std::array<std::array<bool, kNumLegs>, 64> seen{};
  std::array<bool, 64> known{};
  for (int update = 0; update < 40; ++update) {
    const double now = update * kDt;
    if (update == 13) {
      const double switch_time = s.RequestGait(GaitType::kBound, now);
      EXPECT_NEAR(switch_time, 20 * kDt, 1e-9) << "next trot cycle boundary";
    }
    for (int n = 0; n < horizon; ++n) {
      const int k = update + n;
      if (k >= 64) continue;
      const auto c = ContactsInSegment(s, k);
      // A request changes nothing before its switch time (segment 20); windows computed earlier could not know
      // the segments after it.
      if (known[static_cast<size_t>(k)] && (update != 13 || k < 20)) {
        EXPECT_EQ(c, seen[static_cast<size_t>(k)]) << "segment " << k << " changed at update " << update;
      }
      seen[static_cast<size_t>(k)] = c;
      known[static_cast<size_t>(k)] = true;
    }
  }
  // Trot up to segment 19, bound from its phase 0 at segment 20.
  EXPECT_EQ(s.GaitAt(19.5 * kDt), GaitType::kTrot);
  EXPECT_EQ(s.GaitAt(20.5 * kDt), GaitType::kBound);
  const GaitPattern bound = MakeGaitPattern(GaitType::kBound);
  for (int k = 20; k < 40; ++k) {
    const auto c = ContactsInSegment(s, k);
    for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(c[static_cast<size_t>(leg)], bound.InStance(leg, k - 20));
  }
}

TEST(GaitScheduler, TransitionNeverCutsAStanceShort) {
  // Switching at a trot cycle boundary never ends a stance early: every stance that began under trot lasts at
  // least its 5 segments (FL/HR continue into pace's first stance).
  GaitScheduler s(kDt, GaitType::kTrot);
  s.RequestGait(GaitType::kPace, 3 * kDt);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegTiming t = s.Timing(leg, 9.5 * kDt);
    if (t.in_stance) {
      EXPECT_GE(t.stance_duration_s, 5 * kDt - 1e-9) << leg;
    }
  }
}

TEST(GaitScheduler, StandSwitchesAtTheNextSegmentBoundary) {
  GaitScheduler s(kDt, GaitType::kStand);
  EXPECT_NEAR(s.RequestGait(GaitType::kTrot, 3.2 * kDt), 4 * kDt, 1e-12);
  EXPECT_EQ(s.GaitAt(4.01 * kDt), GaitType::kTrot);
  EXPECT_FALSE(s.InStance(1, 4.5 * kDt));  // trot FL starts in swing at phase 0
  // A second request before it takes effect replaces the pending one.
  EXPECT_NEAR(s.RequestGait(GaitType::kPronk, 3.5 * kDt), 4 * kDt, 1e-12);
  EXPECT_EQ(s.GaitAt(4.5 * kDt), GaitType::kPronk);
  // Same gait: nothing changes.
  EXPECT_NEAR(s.RequestGait(GaitType::kPronk, 7 * kDt), 7 * kDt, 1e-12);
}

TEST(GaitScheduler, LeapHoldFlightLandingThenNextGait) {
  GaitScheduler s(kDt, GaitType::kTrot);
  LeapRequest leap;
  leap.lift_off_time_s = 0.5;
  leap.land_time_s = 0.8;
  leap.landing_stance_s = 0.3;
  leap.next_gait = GaitType::kStand;
  // Requested at 0.1 s: the trot cycle ends at 0.26 s, where the hold begins.
  ASSERT_TRUE(s.RequestLeap(leap, 0.1));
  EXPECT_FALSE(s.RequestLeap(leap, 0.1)) << "one leap at a time";
  EXPECT_EQ(s.EpochKindAt(0.2), EpochKind::kGait);
  EXPECT_EQ(s.EpochKindAt(0.3), EpochKind::kLeapHold);
  EXPECT_EQ(s.EpochKindAt(0.6), EpochKind::kLeapFlight);
  EXPECT_EQ(s.EpochKindAt(0.9), EpochKind::kLeapLanding);
  EXPECT_TRUE(s.LeapStartsIn(0.2, 0.3));
  EXPECT_FALSE(s.LeapStartsIn(0.3, 0.6));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_TRUE(s.InStance(leg, 0.27));
    EXPECT_TRUE(s.InStance(leg, 0.499));
    EXPECT_FALSE(s.InStance(leg, 0.5));
    EXPECT_FALSE(s.InStance(leg, 0.799));
    EXPECT_TRUE(s.InStance(leg, 0.8));
    EXPECT_TRUE(s.InStance(leg, 1.5));
    const LegTiming hold = s.Timing(leg, 0.4);
    EXPECT_NEAR(hold.remaining_s, 0.1, 1e-9);
    EXPECT_NEAR(hold.swing_duration_s, 0.3, 1e-9) << "flight length";
    const LegTiming flight = s.Timing(leg, 0.6);
    EXPECT_NEAR(flight.remaining_s, 0.2, 1e-9);
    EXPECT_NEAR(flight.elapsed_s, 0.1, 1e-9);
  }
  EXPECT_EQ(s.GaitAt(1.2), GaitType::kStand);
  // The trot swings that end at the cycle boundary are not cut: FR/HL were in swing in segments 5..9.
  EXPECT_FALSE(s.InStance(0, 0.25));
  EXPECT_NEAR(s.Timing(0, 0.2).remaining_s, 0.06, 1e-9);
}

TEST(GaitScheduler, LeapRejectedWhenLiftOffPrecedesPhaseBoundary) {
  GaitScheduler s(kDt, GaitType::kTrot);
  LeapRequest leap;
  leap.lift_off_time_s = 0.2;  // before the trot cycle ends at 0.26 s
  leap.land_time_s = 0.5;
  EXPECT_FALSE(s.RequestLeap(leap, 0.1));
  leap.lift_off_time_s = 0.3;
  leap.land_time_s = 0.3;
  EXPECT_FALSE(s.RequestLeap(leap, 0.1)) << "landing must follow lift-off";
  EXPECT_FALSE(s.LeapScheduled());
}

TEST(GaitScheduler, GaitAfterLeapCanBeChangedWhilePending) {
  GaitScheduler s(kDt, GaitType::kStand);
  LeapRequest leap;
  leap.lift_off_time_s = 0.104;
  leap.land_time_s = 0.4;
  leap.landing_stance_s = 0.26;
  ASSERT_TRUE(s.RequestLeap(leap, 0.0));
  EXPECT_NEAR(s.RequestGait(GaitType::kTrot, 0.2), 0.66, 1e-12);
  EXPECT_EQ(s.GaitAt(0.7), GaitType::kTrot);
  EXPECT_FALSE(s.InStance(1, 0.67)) << "trot from phase 0 after the landing stance";
}

TEST(GaitScheduler, ResetForgetsTransitionsAndLeaps) {
  GaitScheduler s(kDt, GaitType::kTrot);
  LeapRequest leap;
  leap.lift_off_time_s = 0.5;
  leap.land_time_s = 0.8;
  ASSERT_TRUE(s.RequestLeap(leap, 0.1));
  s.Reset(GaitType::kPace, 0.0);
  EXPECT_FALSE(s.LeapScheduled());
  EXPECT_EQ(s.GaitAt(0.6), GaitType::kPace);
  EXPECT_EQ(s.EpochKindAt(0.6), EpochKind::kGait);
}

TEST(GaitScheduler, LongRunsStayBounded) {
  GaitScheduler s(kDt, GaitType::kStand);
  const GaitType cycle[] = {GaitType::kTrot, GaitType::kBound, GaitType::kWalk, GaitType::kStand};
  double now = 0;
  for (int i = 0; i < 200; ++i) {
    now += 0.5;
    const double at = s.RequestGait(cycle[i % 4], now);
    ASSERT_TRUE(std::isfinite(at)) << "request " << i;
    EXPECT_GE(at, now - 1e-12);
  }
}

}  // namespace
}  // namespace tvmpc::gait
