#include "common/gait/terrain_plane.hpp"

#include <cmath>

namespace tvmpc::gait {

namespace {
constexpr double kMinVerticalNormal = 0.1;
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
