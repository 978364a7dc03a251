#include "sim_bridge/terrain.hpp"

#include <cmath>
#include <limits>

#include "common/config/yaml_config.hpp"

namespace tvmpc::sim {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Signed depth of a sphere in a surface's solid (> 0 penetrating, < 0 = clearance), with normal and
// deepest sphere point. Valid for both touching and separated spheres.
void SignedContact(const TerrainSurface& s, const Eigen::Vector3d& c_W, double r, SurfaceContact* out) {
  if (s.shape == SurfaceShape::kHalfSpace) {
    const Eigen::Vector3d n = s.R_WS.col(2);
    out->normal_W = n;
    out->depth_m = r - n.dot(c_W - s.p_W);
  } else {
    const Eigen::Vector3d c_S = s.R_WS.transpose() * (c_W - s.p_W);
    const Eigen::Vector3d q_S = c_S.cwiseMax(-s.half_extent_m).cwiseMin(s.half_extent_m);
    const Eigen::Vector3d d_S = c_S - q_S;
    const double dist = d_S.norm();
    if (dist > 1e-12) {  // centre outside the box: nearest feature is a face, edge or corner
      out->normal_W = s.R_WS * (d_S / dist);
      out->depth_m = r - dist;
    } else {  // centre inside: push out through the nearest face
      int axis = 0;
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) {
        const double to_face = s.half_extent_m[i] - std::abs(c_S[i]);
        if (to_face < best) {
          best = to_face;
          axis = i;
        }
      }
      Eigen::Vector3d n_S = Eigen::Vector3d::Zero();
      n_S[axis] = c_S[axis] >= 0.0 ? 1.0 : -1.0;
      out->normal_W = s.R_WS * n_S;
      out->depth_m = r + best;
    }
  }
  out->point_W = c_W - r * out->normal_W;
}

}  // namespace

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy_rad) {
  return (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Terrain LoadTerrain(const std::string& path) {
  const config::Node root = config::Node::LoadFile(path);
  Terrain terrain;
  terrain.name = root.Get<std::string>("name");
  const std::vector<config::Node> list = root.ChildList("surfaces");
  int index = 0;
  for (const config::Node& node : list) {
    TerrainSurface s;
    s.name = node.GetOr<std::string>("name", "surface" + std::to_string(index));
    s.shape = node.GetEnum<SurfaceShape>("shape", {{"half_space", SurfaceShape::kHalfSpace},
                                                   {"box", SurfaceShape::kBox}});
    if (node.Has("rpy_deg")) s.R_WS = RotationFromRpy(node.GetVector("rpy_deg", 3) * kDegToRad);
    if (s.shape == SurfaceShape::kHalfSpace) {
      s.p_W = node.GetVector("point_m", 3);
    } else {
      s.p_W = node.GetVector("center_m", 3);
      const Eigen::Vector3d size = node.GetVector("size_m", 3);
      node.Check(size.minCoeff() > 0.0, "size_m", "three positive edge lengths");
      s.half_extent_m = 0.5 * size;
    }
    s.friction = node.Get<double>("friction");
    node.Check(std::isfinite(s.friction) && s.friction >= 0.0 && s.friction <= 5.0, "friction",
               "a friction coefficient in [0, 5]");
    terrain.surfaces.push_back(s);
    ++index;
  }
  root.Finish();
  return terrain;
}

Terrain FlatTerrain(double friction, double height_m) {
  Terrain terrain;
  terrain.name = "flat";
  TerrainSurface s;
  s.name = "ground";
  s.p_W = Eigen::Vector3d(0.0, 0.0, height_m);
  s.friction = friction;
  terrain.surfaces.push_back(s);
  return terrain;
}

bool SphereSurfaceContact(const TerrainSurface& s, const Eigen::Vector3d& c_W, double radius_m,
                          SurfaceContact* out) {
  SignedContact(s, c_W, radius_m, out);
  return out->depth_m > 0.0;
}

double SphereClearance(const Terrain& terrain, const Eigen::Vector3d& c_W, double radius_m) {
  double clearance = std::numeric_limits<double>::infinity();
  SurfaceContact contact;
  for (const TerrainSurface& s : terrain.surfaces) {
    SignedContact(s, c_W, radius_m, &contact);
    clearance = std::min(clearance, -contact.depth_m);
  }
  return clearance;
}

bool TerrainHeightAndNormal(const Terrain& terrain, double x, double y, double* height_m,
                            Eigen::Vector3d* normal_W) {
  double lo = -100.0, hi = 100.0;  // clearance of a point is < 0 at lo and > 0 at hi if a surface exists
  if (!(SphereClearance(terrain, Eigen::Vector3d(x, y, lo), 0.0) < 0.0) ||
      !(SphereClearance(terrain, Eigen::Vector3d(x, y, hi), 0.0) > 0.0)) {
    return false;
  }
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (SphereClearance(terrain, Eigen::Vector3d(x, y, mid), 0.0) > 0.0 ? hi : lo) = mid;
  }
  *height_m = hi;
  // Normal of the surface the point lies on (smallest |clearance| at the found height).
  const Eigen::Vector3d p(x, y, hi);
  double best = std::numeric_limits<double>::infinity();
  SurfaceContact contact;
  for (const TerrainSurface& s : terrain.surfaces) {
    SignedContact(s, p, 0.0, &contact);
    if (std::abs(contact.depth_m) < best) {
      best = std::abs(contact.depth_m);
      *normal_W = contact.normal_W;
    }
  }
  return true;
}

}  // namespace tvmpc::sim
