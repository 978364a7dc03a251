#include "common/gait/swing_trajectory.hpp"

#include <algorithm>

namespace tvmpc::gait {

namespace {
constexpr double kMinDuration = 1e-3;  // [s]
}

QuinticSegment QuinticSegment::Make(double t0_s, double duration_s, const Eigen::Vector3d& p0,
                                    const Eigen::Vector3d& v0, const Eigen::Vector3d& a0, const Eigen::Vector3d& p1,
                                    const Eigen::Vector3d& v1, const Eigen::Vector3d& a1) {
  QuinticSegment q;
  q.t0_s = t0_s;
  q.duration_s = std::max(duration_s, kMinDuration);
  const double T = q.duration_s;
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  // Closed-form solution of the 6 boundary conditions, per coordinate.
  const Eigen::Vector3d dp = p1 - p0 - v0 * T - 0.5 * a0 * T2;
  const Eigen::Vector3d dv = v1 - v0 - a0 * T;
  const Eigen::Vector3d da = a1 - a0;
  q.coefficients.col(0) = p0;
  q.coefficients.col(1) = v0;
  q.coefficients.col(2) = 0.5 * a0;
  q.coefficients.col(3) = (10.0 * dp - 4.0 * dv * T + 0.5 * da * T2) / T3;
  q.coefficients.col(4) = (-15.0 * dp + 7.0 * dv * T - da * T2) / T4;
  q.coefficients.col(5) = (6.0 * dp - 3.0 * dv * T + 0.5 * da * T2) / T5;
  return q;
}

void QuinticSegment::Evaluate(double t_s, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a) const {
  const double raw = t_s - t0_s;
  const double tau = std::clamp(raw, 0.0, duration_s);
  const bool held = raw < -1e-12 || raw > duration_s + 1e-12;  // outside the segment: end values, at rest
  const auto& c = coefficients;
  const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau, t5 = t4 * tau;
  if (p) *p = c.col(0) + c.col(1) * tau + c.col(2) * t2 + c.col(3) * t3 + c.col(4) * t4 + c.col(5) * t5;
  if (v) {
    *v = c.col(1) + 2.0 * c.col(2) * tau + 3.0 * c.col(3) * t2 + 4.0 * c.col(4) * t3 + 5.0 * c.col(5) * t4;
    if (held) v->setZero();
  }
  if (a) {
    *a = 2.0 * c.col(2) + 6.0 * c.col(3) * tau + 12.0 * c.col(4) * t2 + 20.0 * c.col(5) * t3;
    if (held) a->setZero();
  }
}

void SwingTrajectory::Reset(const Eigen::Vector3d& lift_off_world, const Eigen::Vector3d& foothold_world,
                            double lift_off_time_s, double duration_s, double apex_height_m,
                            const Eigen::Vector3d& normal_world) {
  t_lo_ = lift_off_time_s;
  duration_ = std::max(duration_s, kMinDuration);
  apex_ = apex_height_m;
  normal_ = normal_world.normalized();
  foothold_ = foothold_world;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  base_ = QuinticSegment::Make(t_lo_, duration_, lift_off_world, zero, zero, foothold_world, zero, zero);
}

void SwingTrajectory::UpdateFoothold(const Eigen::Vector3d& foothold_world, double now_s) {
  const double t_end = t_lo_ + duration_;
  foothold_ = foothold_world;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  if (now_s >= t_end) {
    base_ = QuinticSegment::Make(t_end, kMinDuration, foothold_world, zero, zero, foothold_world, zero, zero);
    return;
  }
  const double t_start = std::max(now_s, t_lo_);
  Eigen::Vector3d p, v, a;
  base_.Evaluate(t_start, &p, &v, &a);
  base_ = QuinticSegment::Make(t_start, t_end - t_start, p, v, a, foothold_world, zero, zero);
}

double SwingTrajectory::Phase(double t_s) const { return std::clamp((t_s - t_lo_) / duration_, 0.0, 1.0); }

void SwingTrajectory::Evaluate(double t_s, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a) const {
  base_.Evaluate(t_s, p, v, a);
  const double raw = (t_s - t_lo_) / duration_;
  if (raw <= 0.0 || raw >= 1.0) return;
  const double s = raw;
  const double u = 1.0 - s;
  // β = 64 s³u³ (u = 1 − s), dβ/ds = 192 s²u²(u − s), d²β/ds² = 384 s u (u² − 3su + s²).
  const double beta = 64.0 * s * s * s * u * u * u;
  const double dbeta = 192.0 * s * s * u * u * (u - s);
  const double ddbeta = 384.0 * s * u * (u * u - 3.0 * s * u + s * s);
  const double inv_t = 1.0 / duration_;
  if (p) *p += normal_ * (apex_ * beta);
  if (v) *v += normal_ * (apex_ * dbeta * inv_t);
  if (a) *a += normal_ * (apex_ * ddbeta * inv_t * inv_t);
}

}  // namespace tvmpc::gait
