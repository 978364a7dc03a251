#pragma once
// Terrain plane estimate: a least-squares plane through recent stance-foot contact points (the
// paper gets R_p this way, its [20]). Each leg keeps its last `points_per_leg` stance positions (a
// new one is stored when the foot has moved more than `min_spacing_m` from that leg's last
// stored point), so a standing robot gives 4 points and a walking one up to 4·points_per_leg.
// The fit is total least squares (the plane minimizing the sum of squared normal distances:
// normal = eigenvector of the smallest eigenvalue of the points' scatter matrix), normal pointing
// up (+z side). Allocation-free, never throws.
#include <array>

#include <Eigen/Dense>

#include "common/math/plane_frame.hpp"

namespace tvmpc::estimation {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, W
  double offset = 0.0;                                // {p : normal·p = offset} [m]
  double quality = 0.0;                               // 0 (no fit) .. 1
};

struct PlaneFitParams {
  int points_per_leg = 3;       // 1..kMaxPointsPerLeg
  double min_spacing_m = 0.03;  // new point stored when the foot moved this far
  double residual_scale_m = 0.01;  // RMS residual at which quality halves
  double spread_scale_m = 0.05;    // in-plane spread (√λ_mid) at which quality is full
};

class PlaneFit {
 public:
  static constexpr int kMaxPointsPerLeg = 8;
  explicit PlaneFit(const PlaneFitParams& params);

  // Record a stance contact point of `leg` (W, the ground contact point).
  void AddStancePoint(int leg, const Eigen::Vector3d& p_W_contact);
  // Fit over the stored points. With fewer than 3 points or collinear points the previous plane
  // is kept with quality 0.
  const Plane& Fit();
  const Plane& plane() const { return plane_; }
  int num_points() const;
  void Reset();

 private:
  PlaneFitParams params_;
  std::array<std::array<Eigen::Vector3d, kMaxPointsPerLeg>, 4> points_{};
  std::array<int, 4> count_{};  // stored points per leg
  std::array<int, 4> next_{};   // ring index per leg
  std::array<Eigen::Vector3d, 4> last_{};
  Plane plane_;
};

// Rotation R_pl whose columns are two tangent axes and the normal of a plane, in W; the first
// tangent is the world x axis projected into the plane (or y if x is normal to within 1e-6):
// common/math/plane_frame.hpp.
using math::PlaneRotation;

}  // namespace tvmpc::estimation
