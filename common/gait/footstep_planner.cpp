#include "common/gait/footstep_planner.hpp"

#include <algorithm>
#include <cmath>

namespace tvmpc::gait {

namespace {
constexpr double kSideSign[kNumLegs] = {-1.0, 1.0, -1.0, 1.0};

Eigen::Matrix3d YawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

double Finite(double t, double fallback) { return std::isfinite(t) ? t : fallback; }
}  // namespace

Eigen::Vector3d ComputeFoothold(const FootstepParams& params, int leg, const BodyMotion& body,
                                double time_to_touchdown_s, double stance_duration_s, const TerrainPlane& plane) {
  const auto i = static_cast<size_t>(leg);
  const double t_stance = Finite(stance_duration_s, 0.0);
  const double dt = Finite(time_to_touchdown_s, 0.0);
  const Eigen::Vector3d hip =
      params.hip_offsets_body[i] + Eigen::Vector3d(0.0, kSideSign[i] * params.lateral_offset_m, 0.0);
  const Eigen::Vector3d nominal = YawRotation(body.yaw_rad + 0.5 * body.yaw_rate_des_radps * t_stance) * hip;

  const Eigen::Vector3d& v = body.velocity_world;
  const Eigen::Vector3d& v_des = body.velocity_des_world;
  const double height = body.position_world.z() -
                        PlaneHeightAt(plane, body.position_world.x(), body.position_world.y());
  const Eigen::Vector3d yaw_rate(0.0, 0.0, body.yaw_rate_des_radps);
  Eigen::Vector3d correction = 0.5 * t_stance * v + params.velocity_feedback_gain_s * (v - v_des) +
                               (0.5 * height / params.gravity_mps2) * v.cross(yaw_rate);
  for (int k = 0; k < 2; ++k) {
    correction[k] = std::clamp(correction[k], -params.max_correction_m, params.max_correction_m);
  }
  Eigen::Vector3d p = body.position_world + nominal + v_des * dt + correction;
  return ProjectOntoPlane(plane, p);
}

std::array<Eigen::Vector3d, kNumLegs> LandingFootholds(const FootstepParams& params, const Eigen::Vector3d& position,
                                                      const Eigen::Quaterniond& orientation,
                                                      const TerrainPlane& plane) {
  std::array<Eigen::Vector3d, kNumLegs> footholds{};
  const Eigen::Vector3d n = plane.normal_world.normalized();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    const double outward = leg % 2 == 0 ? -1.0 : 1.0;  // right legs (FR, HR) at −y
    const Eigen::Vector3d hip =
        position + orientation * (params.hip_offsets_body[l] + Eigen::Vector3d(0, outward * params.lateral_offset_m, 0));
    footholds[l] = hip - n * DistanceAbovePlane(plane, hip);
  }
  return footholds;
}

bool BuildHorizonSchedule(const GaitScheduler& scheduler, const FootstepParams& params,
                          const ScheduleRequest& request, mpc::HorizonSchedule* schedule, FootPlan* plan) {
  if (request.horizon < 2 || request.horizon > mpc::kMaxHorizon || !(request.dt_s > 0.0)) return false;
  const int n_steps = request.horizon;
  const double now = request.now_s;
  schedule->horizon = n_steps;
  schedule->dt_s = request.dt_s;

  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    const TerrainPlane& plane = request.planes[l];
    const Eigen::Matrix3d r_pl = PlaneRotation(plane.normal_world);

    // Timing now and the next touchdown (the current swing's, or the one after the coming lift-off).
    const LegTiming now_timing = scheduler.Timing(leg, now);
    plan->timing[l] = now_timing;
    double lift_off = kNever;
    double touchdown = kNever;
    double next_stance = kNever;
    if (!now_timing.in_stance) {
      lift_off = now;
      touchdown = now + now_timing.remaining_s;
      next_stance = now_timing.stance_duration_s;
    } else if (std::isfinite(now_timing.remaining_s)) {
      lift_off = now + now_timing.remaining_s;
      const LegTiming swing = scheduler.Timing(leg, lift_off);
      touchdown = lift_off + swing.remaining_s;
      next_stance = swing.stance_duration_s;
    }
    plan->next_lift_off_s[l] = lift_off;
    plan->next_touchdown_s[l] = touchdown;
    const LandingOverride& landing = request.landing;
    auto lands = [&](double t_td) { return landing.active && t_td >= landing.land_time_s - 0.5 * request.dt_s; };
    if (!std::isfinite(touchdown)) {
      plan->next_foothold[l] = request.foot_position_world[l];
    } else if (lands(touchdown)) {
      plan->next_foothold[l] = landing.footholds[l];
    } else {
      plan->next_foothold[l] = ComputeFoothold(params, leg, request.body, touchdown - now, next_stance, plane);
    }

    Eigen::Vector3d foot = request.foot_position_world[l];
    bool previous_contact = now_timing.in_stance;
    const TerrainPlane* surface = &plane;  // the plane under the foot at step n
    Eigen::Matrix3d r_surface = r_pl;
    for (int n = 0; n < n_steps; ++n) {
      const auto s = static_cast<size_t>(n);
      const double t_mid = now + (n + 0.5) * request.dt_s;
      const bool contact = scheduler.InStance(leg, t_mid);
      if (contact && !previous_contact) {
        const LegTiming at = scheduler.Timing(leg, t_mid);
        const double t_td = t_mid - at.elapsed_s;
        if (lands(t_td)) {
          foot = landing.footholds[l];
          if (surface != &landing.plane) {
            surface = &landing.plane;
            r_surface = PlaneRotation(landing.plane.normal_world);
          }
        } else {
          foot = ComputeFoothold(params, leg, request.body, t_td - now, at.stance_duration_s, *surface);
        }
      }
      previous_contact = contact;
      schedule->in_contact[s][l] = contact;
      schedule->foot_position_world[s][l] = foot;
      schedule->plane_rotation[s][l] = r_surface;
      schedule->mu[s][l] = surface->mu;
      schedule->fz_max_n[s][l] = request.fz_max_n;
    }
  }
  return true;
}

}  // namespace tvmpc::gait
