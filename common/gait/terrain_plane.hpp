#pragma once
// A terrain plane under a foot (point + unit normal, world frame) and the geometry the footstep planner and the
// MPC need from it: the plane rotation R_pl (columns tangent1, tangent2, normal in W; paper eq. 16) and the
// projection of a foothold onto the plane.
#include <Eigen/Dense>

#include "common/math/plane_frame.hpp"

namespace tvmpc::gait {

struct TerrainPlane {
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ();  // unit length, pointing out of the ground
  double mu = 0.4;                                          // Coulomb friction coefficient
};

// R_pl of a plane from its normal (common/math/plane_frame.hpp): tangent1 = world x projected into the plane
// (world y if the normal is along x), tangent2 = n × t1, normal.
using math::PlaneRotation;

// Height of the plane above the world xy point (x, y). Planes steeper than ~84° (|n_z| < 0.1) have no useful
// height function; the point's own projection along the normal is then used by ProjectOntoPlane.
double PlaneHeightAt(const TerrainPlane& plane, double x, double y);

// Foothold on the plane: keeps the world x, y of `p` and sets z on the plane (vertical projection), so the footstep
// heuristic's horizontal placement is preserved. For near-vertical planes, orthogonal projection along the normal.
Eigen::Vector3d ProjectOntoPlane(const TerrainPlane& plane, const Eigen::Vector3d& p);

// Signed distance of p from the plane along its normal [m].
double DistanceAbovePlane(const TerrainPlane& plane, const Eigen::Vector3d& p);

}  // namespace tvmpc::gait
