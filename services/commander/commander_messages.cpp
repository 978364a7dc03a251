#include "services/commander/commander_messages.hpp"

#include <algorithm>
#include <cstring>

namespace tvmpc::commander {

namespace {

// The commander's enums mirror the wire enums value for value.
template <typename Mine, typename Wire>
constexpr bool SameEnum() {
  if (Names<Mine>::kNames.size() != msg::EnumNames<Wire>::kNames.size()) return false;
  for (size_t i = 0; i < Names<Mine>::kNames.size(); ++i) {
    const char* a = Names<Mine>::kNames[i];
    const char* b = msg::EnumNames<Wire>::kNames[i];
    while (*a != 0 && *a == *b) ++a, ++b;
    if (*a != *b) return false;
  }
  return true;
}
static_assert(SameEnum<Mode, msg::Mode>());
static_assert(SameEnum<Gait, msg::Gait>());
static_assert(SameEnum<TerrainMode, msg::TerrainMode>());
static_assert(SameEnum<TerrainKind, msg::TerrainKind>());
static_assert(SameEnum<Lifecycle, msg::Lifecycle>());
static_assert(SameEnum<PlannerKind, msg::PlannerKind>());
static_assert(kMaxTerrainPlanes == msg::kMaxTerrainPlanes);

Eigen::Quaterniond Quat(const double (&wxyz)[4]) {
  Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  if (!(q.norm() > 0.5)) return Eigen::Quaterniond::Identity();
  return q.normalized();
}

Eigen::Vector3d Vec3(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

void Put3(const Eigen::Vector3d& v, double (&out)[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}

}  // namespace

void ToMsg(const HighCommand& cmd, uint64_t stamp_ns, msg::HighCmd* out) {
  *out = msg::HighCmd{};
  out->sequence = cmd.sequence;
  out->stamp_ns = stamp_ns;
  out->mode = static_cast<uint8_t>(cmd.mode);
  out->gait = static_cast<uint8_t>(cmd.gait);
  Put3(cmd.velocity_body_m_s, out->velocity_body);
  out->yaw_rate = cmd.yaw_rate_rad_s;
  out->body_height = cmd.body_height_m;
  out->roll = cmd.roll_rad;
  out->pitch = cmd.pitch_rad;
  out->terrain_mode = static_cast<uint8_t>(cmd.terrain_mode);
  Put3(cmd.leap.position_W, out->leap.position);
  out->leap.quaternion[0] = cmd.leap.orientation.w();
  out->leap.quaternion[1] = cmd.leap.orientation.x();
  out->leap.quaternion[2] = cmd.leap.orientation.y();
  out->leap.quaternion[3] = cmd.leap.orientation.z();
  out->leap.t_liftoff_s = cmd.leap.t_liftoff_s;
  out->leap.t_land_s = cmd.leap.t_land_s;
  out->leap.trigger = cmd.leap_trigger ? 1 : 0;
}

void ToMsg(const TerrainSpec& terrain, uint64_t stamp_ns, msg::Terrain* out) {
  *out = msg::Terrain{};
  out->stamp_ns = stamp_ns;
  out->kind = static_cast<uint8_t>(terrain.kind);
  const size_t n = std::min(terrain.planes.size(), static_cast<size_t>(msg::kMaxTerrainPlanes));
  out->num_planes = static_cast<int32_t>(n);
  for (size_t i = 0; i < n; ++i) {
    Put3(terrain.planes[i].point_W, out->planes[i].point);
    Put3(terrain.planes[i].normal_W, out->planes[i].normal);
    out->planes[i].mu = terrain.planes[i].mu;
  }
  for (int leg = 0; leg < 4; ++leg) out->leg_plane_index[leg] = terrain.leg_plane_index[static_cast<size_t>(leg)];
}

MotionSample FromGroundTruth(const msg::GroundTruth& m) {
  MotionSample s;
  s.time_s = m.sim_time_s;
  s.position_W = Vec3(m.position);
  s.orientation = Quat(m.quaternion);
  s.velocity_W = Vec3(m.velocity_world);
  s.omega_W = Vec3(m.omega_world);
  return s;
}

MotionSample FromBodyState(const msg::BodyState& m) {
  MotionSample s;
  s.time_s = static_cast<double>(m.stamp_ns) * 1e-9;
  s.position_W = Vec3(m.position);
  s.orientation = Quat(m.quaternion);
  s.velocity_W = Vec3(m.velocity);
  s.omega_W = Vec3(m.omega_world);
  return s;
}

PlanStatsSample FromPlan(const msg::MpcPlan& m) {
  PlanStatsSample p;
  p.planner_kind = m.planner_kind;
  p.solve_time_us = m.stats.solve_time_us;
  p.iterations = m.stats.iterations;
  p.degraded = m.stats.degraded != 0;
  return p;
}

DiagnosticsSample FromDiagnostics(const msg::Diagnostics& m) {
  DiagnosticsSample d;
  d.service.assign(m.service_name, strnlen(m.service_name, sizeof(m.service_name)));
  Lifecycle state = Lifecycle::kError;
  d.state = FromRaw(m.lifecycle_state, &state) ? state : Lifecycle::kError;
  d.loop_rate_hz = m.loop_rate_hz;
  d.loop_time_mean_us = m.loop_time_mean_us;
  d.loop_time_max_us = m.loop_time_max_us;
  d.overruns = m.overruns;
  for (size_t i = 0; i < d.counters.size(); ++i) d.counters[i] = m.counters[i];
  d.last_error.assign(m.last_error, strnlen(m.last_error, sizeof(m.last_error)));
  return d;
}

}  // namespace tvmpc::commander
