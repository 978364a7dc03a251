#include "services/mpc_planner/compare/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "common/gait/footstep_planner.hpp"
#include "common/gait/gait_scheduler.hpp"
#include "common/mpc/convex_mpc.hpp"
#include "common/mpc/tv_mpc.hpp"
#include "common/mpc/srbm_integrator.hpp"

namespace tvmpc::planner::compare {

namespace {

constexpr double kSideSign[mpc::kNumLegs] = {-1.0, 1.0, -1.0, 1.0};

mpc::State Pack(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& l2,
                const Eigen::Quaterniond& q) {
  mpc::State x;
  x << r, v, l2, mpc::QuatToVector(q.normalized());
  return x;
}

// Nominal stance foot of `leg` for a body pose, projected vertically onto the terrain.
Eigen::Vector3d NominalFoot(const gait::FootstepParams& params, const KnownTerrain& terrain, int leg,
                            const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  const auto i = static_cast<size_t>(leg);
  const Eigen::Vector3d hip =
      params.hip_offsets_body[i] + Eigen::Vector3d(0, kSideSign[i] * params.lateral_offset_m, 0);
  const Eigen::Vector3d p = position + orientation.normalized() * hip;
  return gait::ProjectOntoPlane(terrain.PlaneAt(p.x(), p.y()), p);
}

// Speed-preserving projection of a velocity onto the plane with unit normal n.
Eigen::Vector3d AlongPlane(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  const Eigen::Vector3d t = v - v.dot(n) * n;
  return t.norm() > 1e-9 ? Eigen::Vector3d(t * (v.norm() / t.norm())) : Eigen::Vector3d::Zero();
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double idx = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(idx));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (idx - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// The ground plane the walking heuristic uses: the common plane under the four feet when they agree (a slope),
// else a level plane at their mean height under the body (the V valley, as the planner service does).
mpc::TerrainPlane HeuristicGround(const KnownTerrain& terrain, const mpc::FootPositions& feet,
                                  const Eigen::Vector3d& body) {
  const gait::TerrainPlane& first = terrain.PlaneAt(feet[0].x(), feet[0].y());
  bool same = true;
  double z = 0;
  for (const auto& f : feet) {
    const gait::TerrainPlane& p = terrain.PlaneAt(f.x(), f.y());
    same = same && (p.normal_world - first.normal_world).norm() < 1e-9 &&
           std::abs(gait::DistanceAbovePlane(first, p.point_world)) < 1e-9;
    z += gait::PlaneHeightAt(p, body.x(), body.y()) / mpc::kNumLegs;
  }
  if (same) return mpc::TerrainPlane::FromNormal(first.point_world, first.normal_world);
  return mpc::TerrainPlane::FromNormal(Eigen::Vector3d(body.x(), body.y(), z), Eigen::Vector3d::UnitZ());
}

std::unique_ptr<mpc::Planner> MakePlanner(const PlannerConfig& base, PlannerChoice choice, int horizon) {
  if (choice == PlannerChoice::kTvMpc) {
    mpc::TvMpcConfig c = base.tv_mpc;
    c.horizon = horizon;
    c.dt_s = base.dt_s();
    return std::make_unique<mpc::TvMpc>(c);
  }
  mpc::ConvexMpcConfig c = base.convex_mpc;
  c.horizon = horizon;
  c.dt_s = base.dt_s();
  c.body = base.tv_mpc.body;
  return std::make_unique<mpc::ConvexMpc>(c);
}

}  // namespace

void KnownTerrain::Add(const gait::TerrainPlane& plane, double x_min_m, double x_max_m) {
  if (!(x_min_m < x_max_m)) throw std::invalid_argument("KnownTerrain::Add: x_min_m must be < x_max_m");
  if (std::abs(plane.normal_world.norm() - 1.0) > 1e-9 || plane.normal_world.z() <= 0.1) {
    throw std::invalid_argument("KnownTerrain::Add: normal_world must be unit length with z > 0.1");
  }
  surfaces_.push_back({plane, x_min_m, x_max_m});
}

const gait::TerrainPlane& KnownTerrain::PlaneAt(double x, double y) const {
  const Surface* best = &surfaces_.front();
  double best_z = -1e300;
  for (const Surface& s : surfaces_) {
    if (x < s.x_min_m || x >= s.x_max_m) continue;
    const double z = gait::PlaneHeightAt(s.plane, x, y);
    if (z > best_z) {
      best_z = z;
      best = &s;
    }
  }
  return best->plane;
}

double KnownTerrain::HeightAt(double x, double y) const { return gait::PlaneHeightAt(PlaneAt(x, y), x, y); }

double OrientationError(const Eigen::Vector4d& q_a, const Eigen::Vector4d& q_b) {
  const double c = std::abs(q_a.normalized().dot(q_b.normalized()));
  return 2.0 * std::acos(std::min(1.0, c));
}

ScenarioRun RunScenario(const Scenario& sc, const PlannerConfig& base, PlannerChoice choice, int substeps,
                        double plant_scale) {
  if (sc.terrain.empty()) throw std::invalid_argument("scenario " + sc.name + ": no terrain");
  if (sc.horizon < 2 || sc.horizon > mpc::kMaxHorizon) {
    throw std::invalid_argument("scenario " + sc.name + ": horizon out of range 2..kMaxHorizon");
  }
  if (!sc.start_feet.empty() && sc.start_feet.size() != mpc::kNumLegs) {
    throw std::invalid_argument("scenario " + sc.name + ": start_feet needs 4 points");
  }
  const double dt = base.dt_s();
  const int n_h = sc.horizon;
  if (!(plant_scale > 0)) throw std::invalid_argument("RunScenario: plant_scale must be > 0");
  const mpc::SrbmParams& body = base.tv_mpc.body;
  mpc::SrbmParams plant = body;
  plant.mass_kg *= plant_scale;
  plant.inertia_body *= plant_scale;
  std::unique_ptr<mpc::Planner> planner = MakePlanner(base, choice, n_h);

  ScenarioRun run;
  run.scenario = sc.name;
  run.planner = planner->name();
  run.horizon = n_h;
  run.dt_s = dt;

  const bool walking = sc.motion == MotionKind::kWalk;
  gait::GaitScheduler scheduler(dt, walking ? sc.gait : gait::GaitType::kStand, 0.0);

  mpc::State x = mpc::MakeState(plant, sc.start_position, sc.start_velocity, sc.start_orientation,
                                sc.start_omega_world);
  mpc::FootPositions feet;
  for (int leg = 0; leg < mpc::kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    feet[l] = sc.start_feet.empty()
                  ? NominalFoot(base.footstep, sc.terrain, leg, sc.start_position, sc.start_orientation)
                  : sc.start_feet[l];
  }

  // Leap: plan and landing footholds (at the target pose, on the terrain there).
  mpc::LeapPlan leap_plan;
  mpc::FootPositions landing_feet;
  bool leap_active = false;
  double trigger_time = 0;

  // Walking evaluation reference, started at settle_s from the state then.
  bool ref_started = false;
  Eigen::Vector3d ref_position = Eigen::Vector3d::Zero();
  double ref_yaw = 0;

  const int steps = static_cast<int>(std::lround(sc.duration_s / dt));
  mpc::PlannerInput input;
  mpc::PlannerOutput output;
  gait::FootPlan foot_plan;
  std::vector<double> solve_times;
  run.steps.reserve(static_cast<size_t>(steps));
  ScenarioMetrics& m = run.metrics;
  m.min_pyramid_margin_n = 1e300;
  const double psi0 = mpc::HeadingYaw(sc.start_orientation);

  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    const mpc::MeasuredState now = mpc::MeasureSrbm(plant, x);
    const double heading = mpc::HeadingYaw(now.orientation);
    input.restart = k == 0;

    if (sc.motion == MotionKind::kLeap && !leap_active && t >= sc.leap.trigger_s - 1e-9) {
      gait::LeapRequest request;
      request.lift_off_time_s = t + sc.leap.lift_off_after_s;
      request.land_time_s = t + sc.leap.land_after_s;
      request.landing_stance_s = sc.leap.landing_stance_s;
      request.next_gait = gait::GaitType::kStand;
      if (!scheduler.RequestLeap(request, t)) {
        throw std::invalid_argument("scenario " + sc.name + ": the gait scheduler rejected the leap");
      }
      leap_active = true;
      trigger_time = t;
      run.trigger_step = k;
      leap_plan.start_position = now.position_world;
      leap_plan.start_orientation = now.orientation;
      leap_plan.target_position = sc.leap.target_position;
      leap_plan.target_orientation = sc.leap.target_orientation;
      leap_plan.lift_off_s = sc.leap.lift_off_after_s;
      leap_plan.landing_s = sc.leap.land_after_s;
      for (int leg = 0; leg < mpc::kNumLegs; ++leg) {
        landing_feet[static_cast<size_t>(leg)] = NominalFoot(base.footstep, sc.terrain, leg, sc.leap.target_position,
                                                             sc.leap.target_orientation);
      }
      input.restart = true;  // the paper: the iteration restarts at k = 1 with the leap heuristic
    }

    // Walking command for this step (world frame, along the ground plane).
    const mpc::TerrainPlane ground = HeuristicGround(sc.terrain, feet, now.position_world);
    const Eigen::Vector3d up = sc.alignment == mpc::BodyAlignment::kPlane ? ground.normal() : Eigen::Vector3d::UnitZ();
    auto command_velocity = [&](double yaw) {
      const Eigen::Vector3d v = sc.velocity_follows_heading ? Eigen::Vector3d(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * sc.velocity)
                                                            : sc.velocity;
      return AlongPlane(v, ground.normal());
    };
    const Eigen::Vector3d v_cmd = walking ? command_velocity(heading) : Eigen::Vector3d::Zero();

    // Horizon schedule from common/gait, then the known terrain per foot and step.
    gait::ScheduleRequest request;
    request.now_s = t;
    request.horizon = n_h;
    request.dt_s = dt;
    request.body.position_world = now.position_world;
    request.body.yaw_rad = heading;
    request.body.velocity_world = now.velocity_world;
    request.body.velocity_des_world = v_cmd;
    request.body.yaw_rate_des_radps = walking ? sc.yaw_rate_rad_s : 0.0;
    request.foot_position_world = feet;
    for (int leg = 0; leg < mpc::kNumLegs; ++leg) {
      const auto l = static_cast<size_t>(leg);
      request.planes[l] = sc.terrain.PlaneAt(feet[l].x(), feet[l].y());
    }
    request.fz_max_n = base.fz_max_n;
    if (!gait::BuildHorizonSchedule(scheduler, base.footstep, request, &input.schedule, &foot_plan)) {
      throw std::invalid_argument("scenario " + sc.name + ": BuildHorizonSchedule rejected the request");
    }
    for (int n = 0; n < n_h; ++n) {
      const auto s = static_cast<size_t>(n);
      const double t_mid = t + (n + 0.5) * dt;
      for (int leg = 0; leg < mpc::kNumLegs; ++leg) {
        const auto l = static_cast<size_t>(leg);
        Eigen::Vector3d& foot = input.schedule.foot_position_world[s][l];
        if (leap_active && t_mid >= trigger_time + sc.leap.land_after_s) {
          foot = landing_feet[l];
        } else if (input.schedule.in_contact[s][l]) {
          foot = gait::ProjectOntoPlane(sc.terrain.PlaneAt(foot.x(), foot.y()), foot);
        }
        const gait::TerrainPlane& plane = sc.terrain.PlaneAt(foot.x(), foot.y());
        input.schedule.plane_rotation[s][l] = gait::PlaneRotation(plane.normal_world);
        input.schedule.mu[s][l] = plane.mu;
      }
    }

    // Heuristic reference x*_H and the evaluation reference of this step.
    mpc::State reference = mpc::State::Zero();
    Eigen::Vector3d v_ref = Eigen::Vector3d::Zero();
    switch (sc.motion) {
      case MotionKind::kWalk: {
        mpc::LocomotionCommand lc;
        lc.velocity_world = v_cmd;
        lc.yaw_rate_rad_s = sc.yaw_rate_rad_s;
        lc.body_height_m = sc.body_height_m;
        lc.roll_rad = sc.roll_rad(t);
        mpc::WalkingHeuristic(body, now, lc, ground, sc.alignment, n_h, dt, &input.heuristic);
        if (t >= sc.settle_s - 1e-9) {
          if (!ref_started) {
            ref_started = true;
            ref_position = now.position_world;
            ref_yaw = heading;
          } else {
            ref_yaw += sc.yaw_rate_rad_s * dt;
            ref_position += command_velocity(ref_yaw) * dt;
          }
          // Keep the commanded height above the ground plane along its normal.
          const double h = ground.normal().dot(ref_position - ground.point_world);
          ref_position += (sc.body_height_m - h) * ground.normal();
          v_ref = command_velocity(ref_yaw);
          const Eigen::Quaterniond q_ref = mpc::PlaneAlignedOrientation(up, ref_yaw, sc.roll_rad(t), 0);
          reference = Pack(ref_position, v_ref, Eigen::Vector3d::Zero(), q_ref);
        } else {
          reference = input.heuristic[0];
        }
        break;
      }
      case MotionKind::kOscillate: {
        const double w = 2.0 * M_PI * sc.roll_frequency_hz;
        const Eigen::AngleAxisd yaw0(psi0, Eigen::Vector3d::UnitZ());
        for (int n = 0; n <= n_h; ++n) {
          const double tn = t + n * dt;
          const Eigen::Quaterniond q =
              yaw0 * Eigen::AngleAxisd(sc.roll_amplitude_rad * std::sin(w * tn), Eigen::Vector3d::UnitX());
          const Eigen::Vector3d omega = (yaw0 * Eigen::Vector3d::UnitX()) * (sc.roll_amplitude_rad * w * std::cos(w * tn));
          const Eigen::Matrix3d R = q.toRotationMatrix();
          input.heuristic[static_cast<size_t>(n)] =
              Pack(sc.start_position, Eigen::Vector3d::Zero(), R * body.inertia_body * R.transpose() * omega, q);
        }
        reference = input.heuristic[0];
        break;
      }
      case MotionKind::kLeap:
        if (leap_active) {
          mpc::LeapHeuristic(body, leap_plan, t - trigger_time, n_h, dt, &input.heuristic);
        } else {
          mpc::HoldPoseHeuristic(sc.start_position, sc.start_orientation, n_h, &input.heuristic);
        }
        reference = input.heuristic[0];
        v_ref = reference.segment<3>(mpc::kVel);
        break;
      case MotionKind::kHold:
        mpc::HoldPoseHeuristic(sc.hold_position, sc.hold_orientation, n_h, &input.heuristic);
        reference = input.heuristic[0];
        break;
    }
    input.measured = now;

    StepRecord rec;
    rec.time_s = t;
    rec.state = x;
    rec.reference = reference;
    rec.feet = feet;
    const mpc::PlannerStatus status = planner->Update(input, &output);
    rec.solved = status == mpc::PlannerStatus::kOk;
    rec.solve_time_us = output.solve_time_us;
    solve_times.push_back(output.solve_time_us);
    if (!rec.solved) ++m.planner_failures;
    rec.force = rec.solved ? output.forces[0] : mpc::Input::Zero();
    if (rec.solved) rec.predicted = output.predicted;
    for (int leg = 0; leg < mpc::kNumLegs; ++leg) {
      const auto l = static_cast<size_t>(leg);
      rec.contact[l] = input.schedule.in_contact[0][l];
      if (!rec.contact[l]) continue;
      const Eigen::Vector3d f = input.schedule.plane_rotation[0][l].transpose() * rec.force.segment<3>(3 * leg);
      const double mu = input.schedule.mu[0][l];
      const double margin = std::min({mu * f.z() - std::abs(f.x()), mu * f.z() - std::abs(f.y()), f.z(),
                                      input.schedule.fz_max_n[0][l] - f.z()});
      m.min_pyramid_margin_n = std::min(m.min_pyramid_margin_n, margin);
      m.max_pyramid_violation_n = std::max(m.max_pyramid_violation_n, -margin);
    }
    if (run.lift_off_step < 0 && leap_active &&
        std::none_of(rec.contact.begin(), rec.contact.end(), [](bool c) { return c; })) {
      run.lift_off_step = k;
    }
    run.steps.push_back(rec);

    // Fall check on the state before the step.
    const double height = x(2) - sc.terrain.HeightAt(x(0), x(1));
    const double ori_error = OrientationError(x.segment<4>(mpc::kQuat), reference.segment<4>(mpc::kQuat));
    m.max_orientation_error_rad = std::max(m.max_orientation_error_rad, ori_error);
    if (!x.allFinite() || height < sc.bounds.min_height_m || height > sc.bounds.max_height_m ||
        ori_error > sc.bounds.max_orientation_error_rad) {
      m.fell = true;
      char buf[160];
      std::snprintf(buf, sizeof buf, "fell at t = %.2f s (height %.3f m, orientation error %.2f rad)", t, height,
                    ori_error);
      m.failure_reason = buf;
      break;
    }

    x = mpc::IntegrateSrbm(plant, x, rec.force, input.schedule.foot_position_world[0], input.schedule.in_contact[0], dt,
                      substeps);
    // Touchdowns at the next step land where this plan put them.
    for (int leg = 0; leg < mpc::kNumLegs; ++leg) {
      const auto l = static_cast<size_t>(leg);
      if (!input.schedule.in_contact[0][l] && input.schedule.in_contact[1][l]) {
        feet[l] = input.schedule.foot_position_world[1][l];
      }
    }
  }
  run.final_state = x;

  // Errors over [settle, end], goal over the last window.
  double p2 = 0, v2 = 0, o2 = 0;
  int count = 0;
  const double t_end = run.steps.empty() ? 0 : run.steps.back().time_s;
  double goal_p = 0, goal_o = 0;
  int goal_count = 0;
  int goal_first = -1;
  for (size_t i = 0; i < run.steps.size(); ++i) {
    const StepRecord& r = run.steps[i];
    const double pe = (r.state.segment<3>(mpc::kPos) - r.reference.segment<3>(mpc::kPos)).norm();
    const double ve = (r.state.segment<3>(mpc::kVel) - r.reference.segment<3>(mpc::kVel)).norm();
    const double oe = OrientationError(r.state.segment<4>(mpc::kQuat), r.reference.segment<4>(mpc::kQuat));
    if (r.time_s >= sc.settle_s - 1e-9) {
      p2 += pe * pe;
      v2 += ve * ve;
      o2 += oe * oe;
      ++count;
    }
    if (r.time_s >= t_end - sc.bounds.goal_window_s + 1e-9) {
      if (goal_first < 0) goal_first = static_cast<int>(i);
      goal_p += pe;
      goal_o += oe;
      ++goal_count;
    }
  }
  if (count > 0) {
    m.rms_position_error_m = std::sqrt(p2 / count);
    m.rms_velocity_error_m_s = std::sqrt(v2 / count);
    m.rms_orientation_error_rad = std::sqrt(o2 / count);
  }
  if (goal_count > 0) {
    m.final_position_error_m = goal_p / goal_count;
    m.final_orientation_error_rad = goal_o / goal_count;
  }
  if (walking && goal_first >= 0 && !m.fell) {
    const StepRecord& a = run.steps[static_cast<size_t>(goal_first)];
    const double span = run.steps.size() * dt - a.time_s;
    const Eigen::Vector3d mean_v = (x.segment<3>(mpc::kPos) - a.state.segment<3>(mpc::kPos)) / span;
    Eigen::Vector3d mean_ref = Eigen::Vector3d::Zero();
    for (size_t i = static_cast<size_t>(goal_first); i < run.steps.size(); ++i) {
      mean_ref += run.steps[i].reference.segment<3>(mpc::kVel);
    }
    mean_ref /= static_cast<double>(run.steps.size() - static_cast<size_t>(goal_first));
    m.mean_velocity_error_m_s = (mean_v - mean_ref).norm();
    double yaw_travel = 0;
    for (size_t i = static_cast<size_t>(goal_first); i < run.steps.size(); ++i) {
      const mpc::State& next = i + 1 < run.steps.size() ? run.steps[i + 1].state : x;
      yaw_travel += std::remainder(mpc::HeadingYaw(mpc::VectorToQuat(next.segment<4>(mpc::kQuat))) -
                                       mpc::HeadingYaw(mpc::VectorToQuat(run.steps[i].state.segment<4>(mpc::kQuat))),
                                   2 * M_PI);
    }
    m.mean_yaw_rate_error_rad_s = std::abs(yaw_travel / span - sc.yaw_rate_rad_s);
  }
  if (m.min_pyramid_margin_n > 1e299) m.min_pyramid_margin_n = 0;
  m.solve_median_us = Percentile(solve_times, 0.5);
  m.solve_p90_us = Percentile(solve_times, 0.9);

  const SuccessBounds& b = sc.bounds;
  m.goal_reached = !m.fell && m.final_position_error_m <= b.max_final_position_error_m &&
                   m.final_orientation_error_rad <= b.max_final_orientation_error_rad &&
                   (!walking || (m.mean_velocity_error_m_s <= b.max_mean_velocity_error_m_s &&
                                 m.mean_yaw_rate_error_rad_s <= b.max_mean_yaw_rate_error_rad_s));
  const bool pyramids_ok = m.max_pyramid_violation_n <= b.max_pyramid_violation_n;
  m.success = !m.fell && pyramids_ok && m.goal_reached;
  if (m.failure_reason.empty()) {
    char buf[200];
    if (!pyramids_ok) {
      std::snprintf(buf, sizeof buf, "left a plane pyramid by %.3g N", m.max_pyramid_violation_n);
      m.failure_reason = buf;
    } else if (!m.goal_reached) {
      std::snprintf(buf, sizeof buf, "goal missed (final %.3f m / %.3f rad, velocity %.3f m/s, yaw rate %.2f rad/s)",
                    m.final_position_error_m, m.final_orientation_error_rad, m.mean_velocity_error_m_s,
                    m.mean_yaw_rate_error_rad_s);
      m.failure_reason = buf;
    }
  }
  return run;
}

}  // namespace tvmpc::planner::compare
