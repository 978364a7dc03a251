#pragma once
// Typed config of the planner service (configs/mpc_planner.yaml; every key is documented in docs/gait.md).
// LoadPlannerConfig* throw config::ConfigError naming the file and the key (unknown gait names, horizon < 2,
// μ ≤ 0, unknown keys, ...).
#include <string>
#include <vector>

#include "common/config/yaml_config.hpp"
#include "common/gait/footstep_planner.hpp"
#include "common/mpc/convex_mpc.hpp"
#include "common/mpc/tv_mpc_config.hpp"

namespace tvmpc::planner {

enum class PlannerChoice { kTvMpc, kConvexMpc };
// Where the per-foot terrain planes come from.
enum class TerrainSource {
  kKnown,      // the Terrain_ topic (flat ground at z = flat_ground_height_m until one arrives)
  kEstimated,  // BodyState_'s plane estimate (kept while its quality is below min_plane_quality)
};

struct PlannerConfig {
  PlannerChoice planner = PlannerChoice::kTvMpc;
  double control_rate_hz = 500;   // tick rate of body_state [Hz]
  int mpc_period_ticks = 13;      // one plan every M ticks; dt_MPC = M / control_rate_hz
  int horizon = 10;               // N, 2..mpc::kMaxHorizon
  double friction_mu = 0.4;       // μ per foot when the terrain does not give one (> 0)
  double fz_max_n = 120;          // normal force limit per foot [N] (> 0)
  double default_body_height_m = 0.29;  // when the command gives none (≤ 0)
  double late_solve_ms = 26;      // a solve slower than this is published as the shifted previous plan (degraded)
  TerrainSource terrain_source = TerrainSource::kKnown;  // estimated: geometry from the fit, μ still from Terrain_
  double flat_ground_height_m = 0;
  double min_plane_quality = 0.5;  // BodyState_ plane estimates below this are ignored
  gait::GaitType initial_gait = gait::GaitType::kStand;  // gait before the first locomotion command
  double leap_landing_stance_s = 0.3;  // all-stance time after the leap's landing before the stand gait
  // TV-MPC walking reference: it starts at a world desired position integrated from the commanded velocity and kept
  // within this distance of the measured one on each horizontal axis (MIT's rule, as the convex baseline's
  // max_position_error_m); 0 starts it at the measured position (the paper's heuristic, eq. 30-31).
  double max_position_error_m = 0.0;
  gait::FootstepParams footstep;
  mpc::TvMpcConfig tv_mpc;          // horizon and dt_s set from the top-level keys
  mpc::ConvexMpcConfig convex_mpc;  // horizon, dt_s and body shared with tv_mpc

  double dt_s() const { return mpc_period_ticks / control_rate_hz; }
};

PlannerConfig LoadPlannerConfig(const config::Node& root);
PlannerConfig LoadPlannerConfigFile(const std::string& path, const std::vector<std::string>& sets = {});

}  // namespace tvmpc::planner
