#pragma once
// Terrain for the simulator: the ground is the UNION of solid primitives (half-spaces and oriented boxes),
// each with its own Coulomb friction coefficient. A flat floor is one half-space, a slope is a tilted
// half-space, a V-valley is two tilted half-spaces (their union's surface is the valley), steps and leap
// platforms are boxes on a floor. Frames: world W (z up). Units: m, rad.
//
// File format (configs/terrain/*.yaml, every key documented in docs/simulator.md):
//   name: slope_10deg
//   surfaces:
//     - name: ground
//       shape: half_space        # or box
//       point_m: [0, 0, 0]       # half_space: a point on the plane; box: centre_m instead
//       rpy_deg: [0, 10, 0]      # optional (default 0): frame S in W, R_WS = Rz(y) Ry(p) Rx(r); normal = S z
//       friction: 0.8            # Coulomb mu (static = kinetic)
//     - name: step
//       shape: box
//       center_m: [0.6, 0, 0.05]
//       size_m: [0.4, 2.0, 0.1]  # full edge lengths along S x, y, z
//       rpy_deg: [0, 0, 0]
//       friction: 0.8
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace tvmpc::sim {

enum class SurfaceShape { kHalfSpace, kBox };

struct TerrainSurface {
  std::string name;
  SurfaceShape shape = SurfaceShape::kHalfSpace;
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();    // surface frame in world
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();          // half-space: point on plane; box: centre [m]
  Eigen::Vector3d half_extent_m = Eigen::Vector3d::Zero();  // box only: half edge lengths in S [m]
  double friction = 0.8;                                  // Coulomb coefficient [-]
};

struct Terrain {
  std::string name;
  std::vector<TerrainSurface> surfaces;  // empty = no ground at all (free fall)
};

// Geometry of one sphere against one surface. depth_m > 0 means penetration.
struct SurfaceContact {
  double depth_m = 0.0;
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();  // outward surface normal at the contact
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();    // deepest point of the sphere (centre - r n)
};

// Rotation from roll/pitch/yaw [rad]: Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy_rad);

// Loads and validates a terrain file; throws config::ConfigError naming file and key.
Terrain LoadTerrain(const std::string& path);

// A single horizontal half-space through z = height_m.
Terrain FlatTerrain(double friction, double height_m = 0.0);

// Sphere (centre c_W, radius r) against surface s. Returns false (and leaves *out with depth <= 0) when
// the sphere does not touch the solid. Allocation-free; never throws.
bool SphereSurfaceContact(const TerrainSurface& s, const Eigen::Vector3d& c_W, double radius_m,
                          SurfaceContact* out);

// Signed clearance of a sphere from the terrain: the smallest (distance - radius) over all surfaces,
// negative when penetrating. +infinity when the terrain is empty.
double SphereClearance(const Terrain& terrain, const Eigen::Vector3d& c_W, double radius_m);

// Height of the terrain surface above (x, y) (highest surface along the vertical) and its outward normal
// there. Returns false when no surface lies within [-100, 100] m below/above. Setup-time helper.
bool TerrainHeightAndNormal(const Terrain& terrain, double x, double y, double* height_m,
                            Eigen::Vector3d* normal_W);

}  // namespace tvmpc::sim
