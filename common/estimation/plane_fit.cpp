#include "common/estimation/plane_fit.hpp"

#include <algorithm>
#include <cmath>

namespace tvmpc::estimation {

PlaneFit::PlaneFit(const PlaneFitParams& params) : params_(params) {
  params_.points_per_leg = std::clamp(params_.points_per_leg, 1, kMaxPointsPerLeg);
}

void PlaneFit::Reset() {
  count_.fill(0);
  next_.fill(0);
  plane_ = Plane{};
}

int PlaneFit::num_points() const { return count_[0] + count_[1] + count_[2] + count_[3]; }

void PlaneFit::AddStancePoint(int leg, const Eigen::Vector3d& p) {
  if (leg < 0 || leg >= 4 || !p.allFinite()) return;
  if (count_[leg] > 0) {
    const double moved = (p - last_[leg]).norm();
    if (moved < params_.min_spacing_m) {
      // Same foothold: refine the stored point (the stance estimate keeps improving).
      const int last_index = (next_[leg] + params_.points_per_leg - 1) % params_.points_per_leg;
      points_[leg][last_index] = p;
      last_[leg] = p;
      return;
    }
  }
  points_[leg][next_[leg]] = p;
  next_[leg] = (next_[leg] + 1) % params_.points_per_leg;
  count_[leg] = std::min(count_[leg] + 1, params_.points_per_leg);
  last_[leg] = p;
}

const Plane& PlaneFit::Fit() {
  const int n = num_points();
  if (n < 3) {
    plane_.quality = 0.0;
    return plane_;
  }
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < 4; ++leg)
    for (int i = 0; i < count_[leg]; ++i) centroid += points_[leg][i];
  centroid /= n;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int leg = 0; leg < 4; ++leg)
    for (int i = 0; i < count_[leg]; ++i) {
      const Eigen::Vector3d d = points_[leg][i] - centroid;
      scatter += d * d.transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);  // eigenvalues ascending
  const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0.0) / n;
  const double spread = std::sqrt(lambda(1));  // smaller in-plane extent
  if (spread < 1e-3) {  // collinear or coincident points: the plane is undetermined
    plane_.quality = 0.0;
    return plane_;
  }
  Eigen::Vector3d normal = eig.eigenvectors().col(0).normalized();
  if (normal.z() < 0) normal = -normal;
  const double rms = std::sqrt(lambda(0));
  plane_.normal = normal;
  plane_.offset = normal.dot(centroid);
  const double fit = 1.0 / (1.0 + std::pow(rms / params_.residual_scale_m, 2));
  const double coverage = std::min(1.0, spread / params_.spread_scale_m);
  plane_.quality = fit * coverage;
  return plane_;
}

}  // namespace tvmpc::estimation
