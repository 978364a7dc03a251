#pragma once
// Swing-foot trajectory from the lift-off position to the foothold (world frame), C² in time:
//   p(t) = b(t) + n H β(s),  s = (t − t_lo) / T
// b(t): quintic from the lift-off position to the foothold with zero velocity and acceleration at both ends;
// β(s) = 64 s³ (1 − s)³: zero value, slope and curvature at s = 0 and 1, β(½) = 1, so the foot rises by the apex
// height H along the landing-plane normal n at mid-swing (above the chord between lift-off and foothold).
// UpdateFoothold() re-plans b from its current position, velocity and acceleration to the new foothold over the
// remaining time, so position, velocity and acceleration stay continuous. Before t_lo / after touchdown the foot
// holds its start / end point with zero velocity. Evaluate() never allocates or throws.
#include <Eigen/Dense>

namespace tvmpc::gait {

// A quintic in time matching position, velocity and acceleration at both ends (per coordinate).
struct QuinticSegment {
  double t0_s = 0;
  double duration_s = 0;
  Eigen::Matrix<double, 3, 6> coefficients = Eigen::Matrix<double, 3, 6>::Zero();  // p(τ) = Σ c_k τ^k, τ = t − t0

  static QuinticSegment Make(double t0_s, double duration_s, const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                             const Eigen::Vector3d& a0, const Eigen::Vector3d& p1, const Eigen::Vector3d& v1,
                             const Eigen::Vector3d& a1);
  // τ is clamped to [0, duration]; outside it the end values are held with zero velocity/acceleration.
  void Evaluate(double t_s, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a) const;
};

class SwingTrajectory {
 public:
  SwingTrajectory() = default;
  // Start a swing at lift_off_time_s lasting duration_s (> 0; a non-positive duration is treated as 1 ms).
  void Reset(const Eigen::Vector3d& lift_off_world, const Eigen::Vector3d& foothold_world, double lift_off_time_s,
             double duration_s, double apex_height_m, const Eigen::Vector3d& normal_world);
  // Move the target mid-swing (at now_s) without a jump in position, velocity or acceleration. After touchdown
  // the end point is simply replaced (nothing is moving any more).
  void UpdateFoothold(const Eigen::Vector3d& foothold_world, double now_s);

  void Evaluate(double t_s, Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a) const;
  double Phase(double t_s) const;  // s clamped to [0, 1]
  const Eigen::Vector3d& foothold() const { return foothold_; }
  double lift_off_time_s() const { return t_lo_; }
  double touchdown_time_s() const { return t_lo_ + duration_; }

 private:
  QuinticSegment base_;
  Eigen::Vector3d foothold_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_ = Eigen::Vector3d::UnitZ();
  double apex_ = 0;
  double t_lo_ = 0;
  double duration_ = 1e-3;
};

}  // namespace tvmpc::gait
