#include "common/gait/gait_scheduler.hpp"

#include <cmath>
#include <stdexcept>

namespace tvmpc::gait {

namespace {
constexpr double kTimeEps = 1e-9;         // [s] two times closer than this are the same instant
constexpr double kSegmentEps = 1e-7;      // [segments] rounding guard when locating a segment
constexpr double kStepBack = 1e-7;        // [s] probe just before a boundary
constexpr int kScanBreaks = 200;          // boundaries scanned forward/backward by Timing()
}  // namespace

GaitScheduler::GaitScheduler(double segment_s, GaitType initial, double start_time_s) : segment_s_(segment_s) {
  if (!(segment_s > 0.0)) {
    throw std::invalid_argument("GaitScheduler: segment_s must be > 0, got " + std::to_string(segment_s));
  }
  Reset(initial, start_time_s);
}

void GaitScheduler::Reset(GaitType initial, double start_time_s) {
  epochs_[0].pattern = MakeGaitPattern(initial);
  epochs_[0].gait = initial;
  epochs_[0].kind = EpochKind::kGait;
  epochs_[0].start_s = start_time_s;
  num_epochs_ = 1;
}

int GaitScheduler::EpochIndexAt(double t_s) const {
  int index = 0;
  for (int i = 1; i < num_epochs_; ++i) {
    if (epochs_[static_cast<size_t>(i)].start_s <= t_s + kTimeEps) index = i;
  }
  return index;
}

long long GaitScheduler::SegmentIndex(const Epoch& e, double t_s) const {
  return static_cast<long long>(std::floor((t_s - e.start_s) / segment_s_ + kSegmentEps));
}

double GaitScheduler::NextBreak(double t_s) const {
  const int i = EpochIndexAt(t_s);
  const Epoch& e = epochs_[static_cast<size_t>(i)];
  double b = e.start_s + static_cast<double>(SegmentIndex(e, t_s) + 1) * segment_s_;
  if (i + 1 < num_epochs_ && epochs_[static_cast<size_t>(i + 1)].start_s < b - kTimeEps) {
    b = epochs_[static_cast<size_t>(i + 1)].start_s;
  }
  return b;
}

double GaitScheduler::PrevBreak(double t_s) const {
  const int i = EpochIndexAt(t_s);
  const Epoch& e = epochs_[static_cast<size_t>(i)];
  double b = e.start_s + static_cast<double>(SegmentIndex(e, t_s)) * segment_s_;
  if (i > 0 && b < e.start_s) b = e.start_s;
  return b;
}

bool GaitScheduler::InStance(int leg, double t_s) const {
  if (leg < 0 || leg >= kNumLegs) return false;
  const Epoch& e = epochs_[static_cast<size_t>(EpochIndexAt(t_s))];
  return e.pattern.InStance(leg, SegmentIndex(e, t_s));
}

LegTiming GaitScheduler::Timing(int leg, double t_s) const {
  LegTiming out;
  if (leg < 0 || leg >= kNumLegs) return out;
  const bool stance = InStance(leg, t_s);
  out.in_stance = stance;

  // Forward: the next change, then the length of the interval after it.
  double change = kNever;
  double b = t_s;
  int used = 0;
  for (; used < kScanBreaks; ++used) {
    b = NextBreak(b);
    if (InStance(leg, b) != stance) {
      change = b;
      break;
    }
  }
  double next_length = kNever;
  if (change != kNever) {
    b = change;
    for (int k = used; k < kScanBreaks; ++k) {
      b = NextBreak(b);
      if (InStance(leg, b) == stance) {
        next_length = b - change;
        break;
      }
    }
  }
  // Backward: where the current state began.
  double begin = PrevBreak(t_s);
  for (int k = 0; k < kScanBreaks; ++k) {
    const double p = PrevBreak(begin - kStepBack);
    if (InStance(leg, p) != stance) break;
    begin = p;
  }
  out.elapsed_s = t_s - begin;
  out.remaining_s = change == kNever ? kNever : change - t_s;
  const double current_length = change == kNever ? kNever : change - begin;
  out.phase = change == kNever || current_length <= 0 ? 0.0 : out.elapsed_s / current_length;
  if (stance) {
    out.stance_duration_s = current_length;
    out.swing_duration_s = next_length;
  } else {
    out.swing_duration_s = current_length;
    out.stance_duration_s = next_length;
  }
  return out;
}

GaitType GaitScheduler::GaitAt(double t_s) const { return epochs_[static_cast<size_t>(EpochIndexAt(t_s))].gait; }

EpochKind GaitScheduler::EpochKindAt(double t_s) const {
  return epochs_[static_cast<size_t>(EpochIndexAt(t_s))].kind;
}

bool GaitScheduler::LeapStartsIn(double since_s, double t_s) const {
  for (int i = 0; i < num_epochs_; ++i) {
    const Epoch& e = epochs_[static_cast<size_t>(i)];
    const bool first_leap_epoch =
        e.kind != EpochKind::kGait && (i == 0 || epochs_[static_cast<size_t>(i - 1)].kind == EpochKind::kGait);
    if (first_leap_epoch && e.start_s > since_s + kTimeEps && e.start_s <= t_s + kTimeEps) return true;
  }
  return false;
}

bool GaitScheduler::LeapScheduled() const {
  // The gait after a leap is always the last epoch, so a leap is pending or running while it has not started.
  for (int i = 0; i + 1 < num_epochs_; ++i) {
    if (epochs_[static_cast<size_t>(i)].kind != EpochKind::kGait) return true;
  }
  return false;
}

double GaitScheduler::NextPhaseBoundary(double now_s) const {
  const Epoch& e = epochs_[static_cast<size_t>(EpochIndexAt(now_s))];
  if (now_s <= e.start_s + kTimeEps) return std::max(now_s, e.start_s);
  const double period = e.pattern.IsConstant() ? segment_s_ : segment_s_ * e.pattern.segments;
  const double cycles = std::ceil((now_s - e.start_s) / period - kSegmentEps);
  return e.start_s + cycles * period;
}

void GaitScheduler::Prune(double now_s) {
  const double window = kScanBreaks * segment_s_;
  int drop = 0;
  while (drop + 1 < num_epochs_ && epochs_[static_cast<size_t>(drop + 1)].start_s <= now_s - window) ++drop;
  if (drop == 0) return;
  for (int i = drop; i < num_epochs_; ++i) epochs_[static_cast<size_t>(i - drop)] = epochs_[static_cast<size_t>(i)];
  num_epochs_ -= drop;
}

bool GaitScheduler::Append(const Epoch& epoch) {
  if (num_epochs_ == kMaxEpochs) {
    // Make room by dropping the oldest epoch if it is over; otherwise refuse.
    if (epochs_[1].start_s > epoch.start_s) return false;
    for (int i = 1; i < num_epochs_; ++i) epochs_[static_cast<size_t>(i - 1)] = epochs_[static_cast<size_t>(i)];
    --num_epochs_;
  }
  epochs_[static_cast<size_t>(num_epochs_++)] = epoch;
  return true;
}

double GaitScheduler::RequestGait(GaitType gait, double now_s) {
  Prune(now_s);
  Epoch& last = epochs_[static_cast<size_t>(num_epochs_ - 1)];
  if (last.start_s > now_s + kTimeEps) {
    // Pending: a queued switch or the gait after a leap; it keeps its start time.
    last.pattern = MakeGaitPattern(gait);
    last.gait = gait;
    return last.start_s;
  }
  if (last.gait == gait) return now_s;
  Epoch next;
  next.pattern = MakeGaitPattern(gait);
  next.gait = gait;
  next.kind = EpochKind::kGait;
  next.start_s = NextPhaseBoundary(now_s);
  if (!Append(next)) return kNever;
  return next.start_s;
}

bool GaitScheduler::RequestLeap(const LeapRequest& leap, double now_s) {
  Prune(now_s);
  if (LeapScheduled()) return false;
  const double boundary = NextPhaseBoundary(now_s);
  if (!(leap.lift_off_time_s >= boundary - kTimeEps) || !(leap.land_time_s > leap.lift_off_time_s + kTimeEps) ||
      !(leap.landing_stance_s > 0.0)) {
    return false;
  }
  int keep = num_epochs_;
  if (epochs_[static_cast<size_t>(keep - 1)].start_s > now_s + kTimeEps) --keep;  // the leap replaces a queued switch
  const bool hold = leap.lift_off_time_s > boundary + kTimeEps;
  const int needed = (hold ? 4 : 3);
  if (keep + needed > kMaxEpochs) return false;
  num_epochs_ = keep;
  const GaitType after = leap.next_gait;
  Epoch e;
  e.gait = after;
  if (hold) {
    e.pattern = AllStancePattern(10);
    e.kind = EpochKind::kLeapHold;
    e.start_s = boundary;
    Append(e);
  }
  e.pattern = AllSwingPattern(10);
  e.kind = EpochKind::kLeapFlight;
  e.start_s = leap.lift_off_time_s;
  Append(e);
  e.pattern = AllStancePattern(10);
  e.kind = EpochKind::kLeapLanding;
  e.start_s = leap.land_time_s;
  Append(e);
  e.pattern = MakeGaitPattern(after);
  e.kind = EpochKind::kGait;
  e.start_s = leap.land_time_s + leap.landing_stance_s;
  Append(e);
  return true;
}

}  // namespace tvmpc::gait
