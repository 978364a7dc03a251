#include "services/mpc_planner/planner_config.hpp"

namespace tvmpc::planner {

namespace {

gait::FootstepParams LoadFootstep(const config::Node& node) {
  gait::FootstepParams p;
  p.lateral_offset_m = node.GetOr<double>("lateral_offset_m", p.lateral_offset_m);
  p.velocity_feedback_gain_s = node.GetOr<double>("velocity_feedback_gain_s", p.velocity_feedback_gain_s);
  p.max_correction_m = node.GetOr<double>("max_correction_m", p.max_correction_m);
  if (node.Has("hip_offsets_body_m")) {
    const Eigen::VectorXd v = node.GetVector("hip_offsets_body_m", 3 * gait::kNumLegs);
    for (int leg = 0; leg < gait::kNumLegs; ++leg) p.hip_offsets_body[static_cast<size_t>(leg)] = v.segment<3>(3 * leg);
  }
  node.Check(p.max_correction_m >= 0, "max_correction_m", "a number >= 0");
  return p;
}

}  // namespace

PlannerConfig LoadPlannerConfig(const config::Node& root) {
  PlannerConfig c;
  c.planner = root.GetEnum<PlannerChoice>("planner", {{"tv_mpc", PlannerChoice::kTvMpc},
                                                      {"convex_mpc", PlannerChoice::kConvexMpc}});
  c.control_rate_hz = root.GetOr<double>("control_rate_hz", c.control_rate_hz);
  root.Check(c.control_rate_hz > 0, "control_rate_hz", "a positive rate [Hz]");
  c.mpc_period_ticks = root.GetOr<int>("mpc_period_ticks", c.mpc_period_ticks);
  root.Check(c.mpc_period_ticks >= 1, "mpc_period_ticks", "an integer >= 1");
  c.horizon = root.GetOr<int>("horizon", c.horizon);
  root.Check(c.horizon >= 2 && c.horizon <= mpc::kMaxHorizon, "horizon",
             "an integer in 2.." + std::to_string(mpc::kMaxHorizon));
  c.friction_mu = root.GetOr<double>("friction_mu", c.friction_mu);
  root.Check(c.friction_mu > 0, "friction_mu", "a friction coefficient > 0");
  c.fz_max_n = root.GetOr<double>("fz_max_n", c.fz_max_n);
  root.Check(c.fz_max_n > 0, "fz_max_n", "a force > 0 [N]");
  c.default_body_height_m = root.GetOr<double>("default_body_height_m", c.default_body_height_m);
  root.Check(c.default_body_height_m > 0, "default_body_height_m", "a height > 0 [m]");
  c.late_solve_ms = root.GetOr<double>("late_solve_ms", c.late_solve_ms);
  root.Check(c.late_solve_ms > 0, "late_solve_ms", "a time > 0 [ms]");
  if (root.Has("terrain_source")) {
    c.terrain_source = root.GetEnum<TerrainSource>(
        "terrain_source", {{"known", TerrainSource::kKnown}, {"estimated", TerrainSource::kEstimated}});
  }
  c.flat_ground_height_m = root.GetOr<double>("flat_ground_height_m", c.flat_ground_height_m);
  c.min_plane_quality = root.GetOr<double>("min_plane_quality", c.min_plane_quality);
  if (root.Has("initial_gait")) c.initial_gait = root.GetEnum<gait::GaitType>("initial_gait", gait::GaitNameChoices());
  c.leap_landing_stance_s = root.GetOr<double>("leap_landing_stance_s", c.leap_landing_stance_s);
  root.Check(c.leap_landing_stance_s > 0, "leap_landing_stance_s", "a time > 0 [s]");
  c.max_position_error_m = root.GetOr<double>("max_position_error_m", c.max_position_error_m);
  root.Check(c.max_position_error_m >= 0 && c.max_position_error_m < 10, "max_position_error_m",
             "a distance in [0, 10) [m] (0: reference from the measured position)");
  if (root.Has("footstep")) c.footstep = LoadFootstep(root.Child("footstep"));

  // The MPC sections: horizon and dt come from the top level only (one source of truth).
  if (root.Has("tv_mpc")) {
    const config::Node tv = root.Child("tv_mpc");
    for (const char* key : {"horizon", "dt_s", "friction_mu", "fz_max_n"}) {
      if (tv.Has(key)) tv.Fail(key, "set it at the top level of the planner config, not under tv_mpc");
    }
    c.tv_mpc = mpc::LoadTvMpcConfig(tv);
  }
  c.tv_mpc.horizon = c.horizon;
  c.tv_mpc.dt_s = c.dt_s();
  c.tv_mpc.friction_mu = c.friction_mu;
  c.tv_mpc.fz_max_n = c.fz_max_n;
  try {
    mpc::ValidateTvMpcConfig(c.tv_mpc);
  } catch (const std::invalid_argument& e) {
    root.Fail("tv_mpc", e.what());
  }
  if (root.Has("convex_mpc")) {
    c.convex_mpc = mpc::LoadConvexMpcConfig(root.Child("convex_mpc"), c.horizon, c.dt_s(), c.tv_mpc.body);
  } else {
    c.convex_mpc.horizon = c.horizon;
    c.convex_mpc.dt_s = c.dt_s();
    c.convex_mpc.body = c.tv_mpc.body;
  }
  root.Finish();
  return c;
}

PlannerConfig LoadPlannerConfigFile(const std::string& path, const std::vector<std::string>& sets) {
  return LoadPlannerConfig(config::Node::LoadFile(path, sets));
}

}  // namespace tvmpc::planner
