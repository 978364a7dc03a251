#pragma once
// Contact schedule as a function of time: a short list of epochs, each a gait pattern started at its phase 0 at a
// known time. Gait changes and leaps append epochs that begin at a phase boundary of the running gait, so the
// schedule is one piecewise function of time and the horizon windows seen at successive MPC updates agree wherever
// they overlap (the paper's "concatenation"; rule in docs/gait.md).
//
// Times are seconds on the controller clock (tick / rate). Contact is constant on each MPC segment of an epoch;
// queries at a boundary belong to the segment that starts there. Queries never allocate and never throw; requests
// return false when rejected.
#include <array>
#include <limits>

#include "common/gait/gait_pattern.hpp"

namespace tvmpc::gait {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

// What an epoch is, for diagnostics and the planner (a leap restarts the MPC iteration).
enum class EpochKind { kGait, kLeapHold, kLeapFlight, kLeapLanding };

// Contact timing of one leg at one time.
struct LegTiming {
  bool in_stance = true;
  double phase = 0;              // 0..1 through the current stance or swing (0 when it never ends)
  double elapsed_s = 0;          // since the current stance/swing began (bounded by the scan window)
  double remaining_s = kNever;   // until the contact state changes; kNever if not within the scan window
  double stance_duration_s = kNever;  // current stance, or the next one when in swing
  double swing_duration_s = kNever;   // current swing, or the next one when in stance
};

// A leap in absolute controller time: all-stance hold until lift_off_time_s, all-swing flight until land_time_s,
// all-stance landing for landing_stance_s, then `next_gait` from its phase 0.
struct LeapRequest {
  double lift_off_time_s = 0;
  double land_time_s = 0;
  double landing_stance_s = 0.3;
  GaitType next_gait = GaitType::kStand;
};

class GaitScheduler {
 public:
  static constexpr int kMaxEpochs = 8;

  // segment_s = dt_MPC. Throws std::invalid_argument if segment_s <= 0.
  GaitScheduler(double segment_s, GaitType initial, double start_time_s = 0.0);
  // Forget every epoch: `initial` from start_time_s (e.g. after a simulator reset sent time backwards).
  void Reset(GaitType initial, double start_time_s);

  // Switch to `gait` at the first phase boundary of the running gait at or after now_s (a cycle end; any segment
  // boundary for stand). A pending switch or the gait after a leap is replaced. Returns the time the gait takes over
  // (now_s when it is already the gait in force at the end of the schedule).
  double RequestGait(GaitType gait, double now_s);
  // Schedule a leap: the hold starts at the next phase boundary of the running gait. Rejected (false) if a leap is
  // already scheduled, the times are not increasing, or lift-off comes before that boundary.
  bool RequestLeap(const LeapRequest& leap, double now_s);
  // Drop epochs that ended more than the scan window before now_s (keeps the list bounded).
  void Prune(double now_s);

  bool InStance(int leg, double t_s) const;
  LegTiming Timing(int leg, double t_s) const;
  GaitType GaitAt(double t_s) const;        // the gait of the epoch in force (leap phases report next_gait)
  EpochKind EpochKindAt(double t_s) const;
  // True when a leap hold, flight or landing epoch starts after since_s and at or before t_s.
  bool LeapStartsIn(double since_s, double t_s) const;
  bool LeapScheduled() const;
  double segment_s() const { return segment_s_; }
  // Next time a new gait could take over, if requested at now_s.
  double NextPhaseBoundary(double now_s) const;

 private:
  struct Epoch {
    GaitPattern pattern;
    GaitType gait = GaitType::kStand;
    EpochKind kind = EpochKind::kGait;
    double start_s = 0;
  };
  int EpochIndexAt(double t_s) const;
  bool Append(const Epoch& epoch);
  // Smallest boundary strictly after t_s / largest at or before t_s where contact may change.
  double NextBreak(double t_s) const;
  double PrevBreak(double t_s) const;
  long long SegmentIndex(const Epoch& e, double t_s) const;

  double segment_s_;
  std::array<Epoch, kMaxEpochs> epochs_{};
  int num_epochs_ = 0;
};

}  // namespace tvmpc::gait
