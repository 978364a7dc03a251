#include "services/mpc_planner/planner_core.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/mpc/convex_mpc.hpp"
#include "common/mpc/tv_mpc.hpp"
#include "common/qp/problem_io.hpp"

namespace tvmpc::planner {

namespace {

bool SamePlane(const gait::TerrainPlane& a, const gait::TerrainPlane& b) {
  return (a.point_world - b.point_world).norm() < 1e-9 && (a.normal_world - b.normal_world).norm() < 1e-9;
}

double FiniteOrMinusOne(double t) { return std::isfinite(t) ? t : -1.0; }

bool Finite(const BodyInput& b) {
  return b.state.position_world.allFinite() && b.state.velocity_world.allFinite() &&
         b.state.orientation.coeffs().allFinite() && b.state.omega_world.allFinite() &&
         std::abs(b.state.orientation.norm() - 1.0) < 1e-3 &&
         std::all_of(b.foot_position_world.begin(), b.foot_position_world.end(),
                     [](const Eigen::Vector3d& p) { return p.allFinite(); });
}

}  // namespace

PlannerCore::PlannerCore(const PlannerConfig& config) : config_(config) {
  if (config_.planner == PlannerChoice::kTvMpc) {
    planner_ = std::make_unique<mpc::TvMpc>(config_.tv_mpc);
  } else {
    planner_ = std::make_unique<mpc::ConvexMpc>(config_.convex_mpc);
  }
  scheduler_ = std::make_unique<gait::GaitScheduler>(config_.dt_s(), config_.initial_gait, 0.0);
  requested_gait_ = config_.initial_gait;
  for (auto& p : planes_) {
    p.point_world = Eigen::Vector3d(0, 0, config_.flat_ground_height_m);
    p.mu = config_.friction_mu;
  }
}

PlannerCore::~PlannerCore() = default;

const char* PlannerCore::planner_name() const { return planner_->name(); }

bool PlannerCore::WriteLastQpJson(const std::string& path) const {
  if (config_.planner == PlannerChoice::kTvMpc) {
    qp::Problem problem;
    if (!static_cast<const mpc::TvMpc&>(*planner_).CondensedQpOfLastUpdate(&problem)) return false;
    qp::WriteProblemJson(problem, path);
    return true;
  }
  const qp::Problem* problem = static_cast<const mpc::ConvexMpc&>(*planner_).last_problem();
  if (problem == nullptr) return false;
  qp::WriteProblemJson(*problem, path);
  return true;
}

bool PlannerCore::IsPlanTick(std::uint64_t tick) const {
  const auto period = static_cast<std::uint64_t>(config_.mpc_period_ticks);
  // A tick is planned once; a tick that produced no plan (e.g. its estimate was still initializing) is planned
  // again when its sample comes again (the lockstep simulator repeats tick 0 until a controller answers).
  if (have_planned_tick_ && tick == last_planned_tick_) return !published_last_tick_;
  if (tick % period == 0) return true;
  return have_planned_tick_ && tick > last_planned_tick_ + period;
}

void PlannerCore::UpdatePlanes(const Inputs& in, double now) {
  if (config_.terrain_source == TerrainSource::kKnown) {
    if (!in.terrain.valid) return;  // flat default from the constructor, or the last known terrain
    if (!in.terrain.planes_by_foot || !have_planes_) {
      planes_ = in.terrain.leg_planes;
      have_planes_ = true;
    }
    if (in.terrain.planes_by_foot) {
      // A foot in stance stands on the plane nearest to it; a swinging or flying foot keeps its last plane.
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (!scheduler_->InStance(leg, now)) continue;
        const Eigen::Vector3d& foot = in.body.foot_position_world[static_cast<size_t>(leg)];
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < in.terrain.num_planes; ++i) {
          const gait::TerrainPlane& plane = in.terrain.planes[static_cast<size_t>(i)];
          const double d = std::abs(gait::DistanceAbovePlane(plane, foot));
          if (d < best) {
            best = d;
            planes_[static_cast<size_t>(leg)] = plane;
          }
        }
      }
    }
  } else if (in.body.plane_quality >= config_.min_plane_quality && in.body.plane_normal.norm() > 0.5) {
    const Eigen::Vector3d n = in.body.plane_normal.normalized();
    for (auto& p : planes_) {
      p.normal_world = n;
      p.point_world = n * in.body.plane_offset_m;
    }
    have_estimated_plane_ = true;
  }
  if (config_.terrain_source != TerrainSource::kKnown && in.terrain.valid) {
    // The fit gives the geometry only; friction is the terrain's when one is published (else friction_mu).
    for (int leg = 0; leg < kNumLegs; ++leg) {
      planes_[static_cast<size_t>(leg)].mu = in.terrain.leg_planes[static_cast<size_t>(leg)].mu;
    }
  }
  for (auto& p : planes_) {
    if (!(p.mu > 0)) p.mu = config_.friction_mu;
  }
}

void PlannerCore::UpdateGait(const Inputs& in, double now, Outputs* out) {
  const CommandInput& cmd = in.command;
  const CommandMode mode = cmd.valid ? cmd.mode : CommandMode::kIdle;
  if (!have_mode_ || mode != last_mode_) {
    hold_position_ = in.body.state.position_world;
    hold_yaw_ = mpc::HeadingYaw(in.body.state.orientation);
    desired_position_ = in.body.state.position_world;
    desired_time_ = now;
    restart_next_ = true;
    leap_active_ = false;
    leap_landing_.active = false;
    have_mode_ = true;
    last_mode_ = mode;
  }
  gait::GaitType desired = gait::GaitType::kStand;
  if (mode == CommandMode::kLocomotion) desired = cmd.gait;
  if (mode == CommandMode::kLeap && cmd.leap.trigger && !leap_active_ &&
      (!leap_sequence_seen_ || cmd.sequence != leap_sequence_)) {
    leap_sequence_seen_ = true;
    leap_sequence_ = cmd.sequence;
    gait::LeapRequest request;
    request.lift_off_time_s = now + cmd.leap.lift_off_after_s;
    request.land_time_s = now + cmd.leap.land_after_s;
    request.landing_stance_s = config_.leap_landing_stance_s;
    request.next_gait = gait::GaitType::kStand;
    if (scheduler_->RequestLeap(request, now)) {
      leap_active_ = true;
      leap_trigger_time_ = now;
      leap_plan_.start_position = in.body.state.position_world;
      leap_plan_.start_orientation = in.body.state.orientation;
      leap_plan_.target_position = cmd.leap.target_position;
      leap_plan_.target_orientation = cmd.leap.target_orientation;
      leap_plan_.lift_off_s = cmd.leap.lift_off_after_s;
      leap_plan_.landing_s = cmd.leap.land_after_s;
      leap_landing_.land_time_s = request.land_time_s;
      StartLeapLanding(in);
      restart_next_ = true;
      requested_gait_ = gait::GaitType::kStand;
    } else {
      out->leap_rejected = true;
    }
  }
  if (desired != requested_gait_) {
    scheduler_->RequestGait(desired, now);
    requested_gait_ = desired;
  }
  scheduler_->Prune(now);
}

void PlannerCore::StartLeapLanding(const Inputs& in) {
  // The landing surface: the known plane nearest below the target CoM (the leg planes when no terrain is known).
  const gait::TerrainPlane* below = &planes_[0];
  double best = std::numeric_limits<double>::infinity();
  const bool known = config_.terrain_source == TerrainSource::kKnown && in.terrain.valid && in.terrain.num_planes > 0;
  const int count = known ? in.terrain.num_planes : kNumLegs;
  for (int i = 0; i < count; ++i) {
    const gait::TerrainPlane& plane = known ? in.terrain.planes[static_cast<size_t>(i)] : planes_[static_cast<size_t>(i)];
    const double d = gait::DistanceAbovePlane(plane, leap_plan_.target_position);
    if (d > 0 && d < best) {
      best = d;
      below = &plane;
    }
  }
  leap_landing_.plane = *below;
  leap_landing_.footholds =
      gait::LandingFootholds(config_.footstep, leap_plan_.target_position, leap_plan_.target_orientation, *below);
  leap_landing_.active = true;
}

Eigen::Vector3d PlannerCore::DesiredPosition(const Eigen::Vector3d& velocity_world, const Eigen::Vector3d& measured,
                                             double now) {
  desired_position_ += std::max(0.0, now - desired_time_) * velocity_world;
  desired_time_ = now;
  const double e = config_.max_position_error_m;
  for (int i = 0; i < 2; ++i) {
    desired_position_(i) = std::clamp(desired_position_(i), measured(i) - e, measured(i) + e);
  }
  desired_position_.z() = measured.z();  // the heuristic sets the height above the plane
  return desired_position_;
}

void PlannerCore::FillHeuristic(const Inputs& in, double now) {
  const mpc::SrbmParams& body = config_.tv_mpc.body;
  const int n = config_.horizon;
  const double dt = config_.dt_s();
  mpc::Trajectory& h = planner_input_.heuristic;
  const CommandInput& cmd = in.command;
  const CommandMode mode = cmd.valid ? cmd.mode : CommandMode::kIdle;

  // Ground under the body: the common plane of the four legs, else a level plane at their mean height.
  mpc::TerrainPlane ground;
  const Eigen::Vector3d& r = in.body.state.position_world;
  if (SamePlane(planes_[0], planes_[1]) && SamePlane(planes_[0], planes_[2]) && SamePlane(planes_[0], planes_[3])) {
    ground = mpc::TerrainPlane::FromNormal(planes_[0].point_world, planes_[0].normal_world);
  } else {
    double z = 0;
    for (const auto& p : planes_) z += gait::PlaneHeightAt(p, r.x(), r.y()) / kNumLegs;
    ground = mpc::TerrainPlane::FromNormal(Eigen::Vector3d(r.x(), r.y(), z), Eigen::Vector3d::UnitZ());
  }
  const double height = cmd.valid && cmd.body_height_m > 0 ? cmd.body_height_m : config_.default_body_height_m;
  const mpc::BodyAlignment alignment =
      cmd.alignment == AlignmentMode::kPlane ? mpc::BodyAlignment::kPlane : mpc::BodyAlignment::kLevel;

  if (leap_active_) {
    mpc::LeapHeuristic(body, leap_plan_, now - leap_trigger_time_, n, dt, &h);
  } else if (mode == CommandMode::kLocomotion) {
    mpc::LocomotionCommand lc;
    const double yaw = mpc::HeadingYaw(in.body.state.orientation);
    lc.velocity_world =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(cmd.velocity_body.x(), cmd.velocity_body.y(), 0);
    lc.yaw_rate_rad_s = cmd.yaw_rate_radps;
    lc.body_height_m = height;
    lc.roll_rad = cmd.roll_rad;
    lc.pitch_rad = cmd.pitch_rad;
    mpc::MeasuredState start = in.body.state;
    if (config_.max_position_error_m > 0) {
      // The heuristic's velocity: the command in the ground plane.
      const Eigen::Vector3d v = lc.velocity_world - lc.velocity_world.dot(ground.normal()) * ground.normal();
      start.position_world = DesiredPosition(v, in.body.state.position_world, now);
    }
    mpc::WalkingHeuristic(body, start, lc, ground, alignment, n, dt, &h);
  } else if (mode == CommandMode::kIdle) {
    mpc::HoldPoseHeuristic(in.body.state.position_world, in.body.state.orientation, n, &h);
  } else {
    // Stand (and leap before its trigger): hold the pose captured on entering the mode at the commanded height.
    const Eigen::Vector3d normal = alignment == mpc::BodyAlignment::kPlane ? ground.normal() : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d on_ground(hold_position_.x(), hold_position_.y(),
                                    ground.HeightAt(hold_position_.x(), hold_position_.y()));
    const Eigen::Quaterniond q = mpc::PlaneAlignedOrientation(normal, hold_yaw_, cmd.roll_rad, cmd.pitch_rad);
    mpc::HoldPoseHeuristic(on_ground + ground.normal() * height, q, n, &h);
  }
}

bool PlannerCore::PublishShifted(std::uint64_t tick, std::uint64_t stamp_ns, Outputs* out) {
  if (!have_plan_) return false;
  const Plan& prev = last_plan_;
  const auto period = static_cast<std::uint64_t>(config_.mpc_period_ticks);
  const int shift = tick > prev.tick ? static_cast<int>(std::max<std::uint64_t>(1, (tick - prev.tick + period / 2) / period)) : 0;
  Plan& p = out->plan;
  p = prev;
  const int n = prev.horizon;
  for (int k = 0; k < n; ++k) {
    const auto src = static_cast<size_t>(std::min(k + shift, n - 1));
    p.forces[static_cast<size_t>(k)] = prev.forces[src];
    p.contact[static_cast<size_t>(k)] = prev.contact[src];
  }
  for (int k = 0; k <= n; ++k) p.predicted[static_cast<size_t>(k)] = prev.predicted[static_cast<size_t>(std::min(k + shift, n))];
  p.tick = tick;
  p.stamp_ns = stamp_ns;
  p.degraded = true;
  last_plan_ = p;
  out->plan_ready = true;
  ++degraded_count_;
  return true;
}

void PlannerCore::FillPlan(const Inputs& in, Plan* plan) const {
  const int n = config_.horizon;
  plan->tick = in.tick;
  plan->stamp_ns = in.body.stamp_ns;
  plan->dt_s = config_.dt_s();
  plan->horizon = n;
  for (int k = 0; k < n; ++k) {
    const auto ks = static_cast<size_t>(k);
    plan->forces[ks] = planner_output_.forces[ks];
    plan->contact[ks] = planner_input_.schedule.in_contact[ks];
  }
  for (int k = 0; k <= n; ++k) plan->predicted[static_cast<size_t>(k)] = planner_output_.predicted[static_cast<size_t>(k)];
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    const gait::LegTiming& t = foot_plan_.timing[l];
    plan->footholds[l] = foot_plan_.next_foothold[l];
    plan->phase[l] = t.phase;
    plan->in_swing[l] = !t.in_stance;
    plan->swing_duration_s[l] = FiniteOrMinusOne(t.swing_duration_s);
    plan->stance_duration_s[l] = FiniteOrMinusOne(t.stance_duration_s);
    plan->plane_rotations[l] = gait::PlaneRotation(planes_[l].normal_world);
    plan->friction_mu[l] = planes_[l].mu;
  }
  plan->planner = config_.planner;
  plan->iterations = planner_output_.qp_iterations;
  plan->solve_time_us = planner_output_.solve_time_us;
  plan->status = static_cast<int>(planner_output_.status);
  plan->degraded = false;
}

void PlannerCore::Step(const Inputs& in, Outputs* out) {
  out->plan_ready = false;
  out->solved = false;
  out->leap_rejected = false;
  if (!IsPlanTick(in.tick)) return;
  PlanTick(in, out);
  published_last_tick_ = out->plan_ready;
}

void PlannerCore::PlanTick(const Inputs& in, Outputs* out) {
  if (have_planned_tick_ && in.tick < last_planned_tick_) {
    // Time went backwards (simulator reset): start over as after construction.
    scheduler_->Reset(config_.initial_gait, 0.0);
    requested_gait_ = config_.initial_gait;
    have_plan_ = false;
    have_mode_ = false;
    leap_active_ = false;
    leap_landing_.active = false;
    leap_sequence_seen_ = false;
    have_planes_ = false;
    restart_next_ = true;
  }
  have_planned_tick_ = true;
  last_planned_tick_ = in.tick;
  const double now = TimeOf(in.tick);

  if (!in.body.valid || !Finite(in.body)) {
    PublishShifted(in.tick, in.body.stamp_ns, out);
    return;
  }
  UpdatePlanes(in, now);
  UpdateGait(in, now, out);

  gait::ScheduleRequest request;
  request.now_s = now;
  request.horizon = config_.horizon;
  request.dt_s = config_.dt_s();
  request.body.position_world = in.body.state.position_world;
  request.body.yaw_rad = mpc::HeadingYaw(in.body.state.orientation);
  request.body.velocity_world = in.body.state.velocity_world;
  const bool walking = in.command.valid && in.command.mode == CommandMode::kLocomotion && !leap_active_;
  if (walking) {
    request.body.velocity_des_world = Eigen::AngleAxisd(request.body.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                      Eigen::Vector3d(in.command.velocity_body.x(), in.command.velocity_body.y(), 0);
    request.body.yaw_rate_des_radps = in.command.yaw_rate_radps;
  }
  request.foot_position_world = in.body.foot_position_world;
  request.planes = planes_;
  request.fz_max_n = config_.fz_max_n;
  request.landing = leap_landing_;
  request.landing.active = leap_active_ && leap_landing_.active;
  if (!gait::BuildHorizonSchedule(*scheduler_, config_.footstep, request, &planner_input_.schedule, &foot_plan_)) {
    PublishShifted(in.tick, in.body.stamp_ns, out);
    return;
  }
  FillHeuristic(in, now);
  planner_input_.measured = in.body.state;
  planner_input_.restart = restart_next_;
  restart_next_ = false;

  const mpc::PlannerStatus status = planner_->Update(planner_input_, &planner_output_);
  ++solve_count_;
  out->solved = true;
  const bool late = planner_output_.solve_time_us > 1000.0 * config_.late_solve_ms;
  if (status != mpc::PlannerStatus::kOk || late) {
    if (PublishShifted(in.tick, in.body.stamp_ns, out)) {
      out->plan.status = static_cast<int>(status);
      out->plan.solve_time_us = planner_output_.solve_time_us;
      return;
    }
    if (status != mpc::PlannerStatus::kOk) return;  // nothing good to publish yet
    FillPlan(in, &out->plan);                        // late but valid, and nothing older: publish it, degraded
    out->plan.degraded = true;
    ++degraded_count_;
  } else {
    FillPlan(in, &out->plan);
  }
  last_plan_ = out->plan;
  have_plan_ = true;
  out->plan_ready = true;
}

}  // namespace tvmpc::planner
