#include "common/gait/terrain_plane.hpp"

#include <cmath>

namespace tvmpc::gait {

namespace {
constexpr double kMinVerticalNormal = 0.1;
}

Eigen::Matrix3d PlaneRotation(const Eigen::Vector3d& normal_world) {
  const Eigen::Vector3d n = normal_world.normalized();
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - n.x() * n;
  if (t1.norm() < 1e-6) t1 = Eigen::Vector3d::UnitY() - n.y() * n;
  t1.normalize();
  Eigen::Matrix3d r;
  r.col(0) = t1;
  r.col(1) = n.cross(t1);
  r.col(2) = n;
  return r;
}

double PlaneHeightAt(const TerrainPlane& plane, double x, double y) {
  const Eigen::Vector3d& n = plane.normal_world;
  const Eigen::Vector3d& p0 = plane.point_world;
  if (std::abs(n.z()) < kMinVerticalNormal) return p0.z();
  return p0.z() - (n.x() * (x - p0.x()) + n.y() * (y - p0.y())) / n.z();
}

Eigen::Vector3d ProjectOntoPlane(const TerrainPlane& plane, const Eigen::Vector3d& p) {
  const Eigen::Vector3d n = plane.normal_world.normalized();
  if (std::abs(n.z()) < kMinVerticalNormal) return p - n * n.dot(p - plane.point_world);
  return Eigen::Vector3d(p.x(), p.y(), PlaneHeightAt(plane, p.x(), p.y()));
}

double DistanceAbovePlane(const TerrainPlane& plane, const Eigen::Vector3d& p) {
  return plane.normal_world.normalized().dot(p - plane.point_world);
}

}  // namespace tvmpc::gait
