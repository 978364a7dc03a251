#include "services/mpc_planner/plan_messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace tvmpc::planner {

namespace {

Eigen::Vector3d Vec3(const double* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

Eigen::Quaterniond Quat(const double* wxyz) { return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }

CommandMode ModeOf(std::uint8_t raw) {
  msg::Mode mode = msg::Mode::kPassive;
  if (!msg::FromU8(raw, &mode)) return CommandMode::kIdle;
  switch (mode) {
    case msg::Mode::kStandUp:
    case msg::Mode::kBalance:
    case msg::Mode::kRecoveryStand:
      return CommandMode::kStand;
    case msg::Mode::kLocomotion:
      return CommandMode::kLocomotion;
    case msg::Mode::kLeap:
      return CommandMode::kLeap;
    case msg::Mode::kPassive:
    case msg::Mode::kDamping:
    case msg::Mode::kLieDown:
      return CommandMode::kIdle;
  }
  return CommandMode::kIdle;
}

gait::GaitType GaitOf(std::uint8_t raw) {
  msg::Gait g = msg::Gait::kStand;
  if (!msg::FromU8(raw, &g)) return gait::GaitType::kStand;
  switch (g) {
    case msg::Gait::kStand: return gait::GaitType::kStand;
    case msg::Gait::kTrot: return gait::GaitType::kTrot;
    case msg::Gait::kBound: return gait::GaitType::kBound;
    case msg::Gait::kPronk: return gait::GaitType::kPronk;
    case msg::Gait::kPace: return gait::GaitType::kPace;
    case msg::Gait::kWalk: return gait::GaitType::kWalk;
    case msg::Gait::kGallop: return gait::GaitType::kGallop;
  }
  return gait::GaitType::kStand;
}

}  // namespace

BodyInput FromMsg(const msg::BodyState& m) {
  BodyInput b;
  b.valid = m.status == static_cast<std::uint32_t>(msg::BodyStatus::kOk);
  b.tick = m.tick;
  b.stamp_ns = m.stamp_ns;
  b.state.position_world = Vec3(m.position);
  b.state.velocity_world = Vec3(m.velocity);
  b.state.orientation = Quat(m.quaternion);
  b.state.omega_world = Vec3(m.omega_world);
  for (int leg = 0; leg < kNumLegs; ++leg) b.foot_position_world[static_cast<size_t>(leg)] = Vec3(m.foot_position_world + 3 * leg);
  b.plane_normal = Vec3(m.terrain.normal);
  b.plane_offset_m = m.terrain.offset;
  b.plane_quality = m.terrain.quality;
  return b;
}

CommandInput FromMsg(const msg::HighCmd& m) {
  CommandInput c;
  c.valid = true;
  c.sequence = m.sequence;
  c.mode = ModeOf(m.mode);
  c.gait = GaitOf(m.gait);
  c.velocity_body = Vec3(m.velocity_body);
  c.yaw_rate_radps = m.yaw_rate;
  c.body_height_m = m.body_height;
  c.roll_rad = m.roll;
  c.pitch_rad = m.pitch;
  msg::TerrainMode terrain = msg::TerrainMode::kFlat;
  msg::FromU8(m.terrain_mode, &terrain);
  c.alignment = terrain == msg::TerrainMode::kKnownPlane || terrain == msg::TerrainMode::kEstimatedPlane
                    ? AlignmentMode::kPlane
                    : AlignmentMode::kLevel;
  c.leap.target_position = Vec3(m.leap.position);
  c.leap.target_orientation = Quat(m.leap.quaternion);
  if (!(c.leap.target_orientation.norm() > 0.5)) c.leap.target_orientation = Eigen::Quaterniond::Identity();
  c.leap.target_orientation.normalize();
  c.leap.lift_off_after_s = m.leap.t_liftoff_s;
  c.leap.land_after_s = m.leap.t_land_s;
  c.leap.trigger = m.leap.trigger == 1;
  return c;
}

void FoldCommand(const CommandInput& sample, CommandInput* current) {
  const bool keep = current->valid && current->mode == CommandMode::kLeap && current->leap.trigger &&
                    sample.mode == CommandMode::kLeap && !sample.leap.trigger;
  const LeapInput leap = current->leap;
  const std::uint64_t sequence = current->sequence;
  *current = sample;
  if (keep) {
    current->leap = leap;
    current->sequence = sequence;
  }
}

TerrainInput FromMsg(const msg::Terrain& m, double default_mu) {
  TerrainInput t;
  if (m.num_planes < 1 || m.num_planes > msg::kMaxTerrainPlanes) return t;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int index = m.leg_plane_index[leg];
    if (index < 0 || index >= m.num_planes) return t;
    const msg::TerrainPlane& p = m.planes[index];
    const Eigen::Vector3d n = Vec3(p.normal);
    if (!n.allFinite() || n.norm() < 0.5 || !Vec3(p.point).allFinite()) return t;
    gait::TerrainPlane& out = t.leg_planes[static_cast<size_t>(leg)];
    out.point_world = Vec3(p.point);
    out.normal_world = n.normalized();
    out.mu = p.mu > 0 ? p.mu : default_mu;
  }
  t.num_planes = m.num_planes;
  for (int i = 0; i < m.num_planes; ++i) {
    const msg::TerrainPlane& p = m.planes[i];
    gait::TerrainPlane& out = t.planes[static_cast<size_t>(i)];
    out.point_world = Vec3(p.point);
    out.normal_world = Vec3(p.normal).normalized();
    out.mu = p.mu > 0 ? p.mu : default_mu;
  }
  msg::TerrainKind kind = msg::TerrainKind::kFlat;
  msg::FromU8(m.kind, &kind);
  t.planes_by_foot = kind == msg::TerrainKind::kSteps || kind == msg::TerrainKind::kLeap;
  t.valid = true;
  return t;
}

void ToMsg(const Plan& plan, msg::MpcPlan* out) {
  std::memset(out, 0, sizeof(*out));
  out->tick = plan.tick;
  out->stamp_ns = plan.stamp_ns;
  out->dt = plan.dt_s;
  // The message carries the first msg::kMaxHorizon steps of a longer plan (what the WBC follows).
  const int steps = std::min(plan.horizon, msg::kMaxHorizon);
  out->horizon = steps;
  for (int k = 0; k < steps; ++k) {
    const auto ks = static_cast<size_t>(k);
    for (int i = 0; i < mpc::kInputSize; ++i) out->forces[k * mpc::kInputSize + i] = plan.forces[ks](i);
    for (int leg = 0; leg < kNumLegs; ++leg) out->contact_schedule[k * kNumLegs + leg] = plan.contact[ks][static_cast<size_t>(leg)] ? 1 : 0;
  }
  for (int k = 0; k <= steps; ++k) {
    for (int i = 0; i < mpc::kStateSize; ++i) {
      out->predicted_states[k * mpc::kStateSize + i] = plan.predicted[static_cast<size_t>(k)](i);
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    for (int a = 0; a < 3; ++a) out->footholds[3 * leg + a] = plan.footholds[l](a);
    out->swing.phase[leg] = plan.phase[l];
    out->swing.swing_duration_s[leg] = plan.swing_duration_s[l];
    out->swing.stance_duration_s[leg] = plan.stance_duration_s[l];
    out->swing.in_swing[leg] = plan.in_swing[l] ? 1 : 0;
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) out->plane_rotations[9 * leg + 3 * col + row] = plan.plane_rotations[l](row, col);
    }
    out->friction_mu[leg] = plan.friction_mu[l];
  }
  out->planner_kind = plan.planner == PlannerChoice::kTvMpc ? msg::ToU8(msg::PlannerKind::kTvMpc)
                                                            : msg::ToU8(msg::PlannerKind::kConvexMpc);
  out->stats.iterations = plan.iterations;
  out->stats.solve_time_us = plan.solve_time_us;
  out->stats.status = plan.status;
  out->stats.degraded = plan.degraded ? 1 : 0;
}

}  // namespace tvmpc::planner
