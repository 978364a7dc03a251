#include "common/math/plane_frame.hpp"

namespace tvmpc::math {

namespace {
// Below this length the projection of world x into the plane has no usable direction.
constexpr double kMinTangentNorm = 1e-6;
}  // namespace

Eigen::Matrix3d PlaneRotation(const Eigen::Vector3d& normal_world) {
  const Eigen::Vector3d n = normal_world.normalized();
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - n.x() * n;
  if (t1.norm() < kMinTangentNorm) t1 = Eigen::Vector3d::UnitY() - n.y() * n;
  t1.normalize();
  Eigen::Matrix3d r;
  r.col(0) = t1;
  r.col(1) = n.cross(t1);
  r.col(2) = n;
  return r;
}

}  // namespace tvmpc::math
