#pragma once
// Core of the planner service: body state + command + terrain → gait schedule (common/gait) → heuristic reference
// (common/mpc/heuristics) → the configured planner (TvMpc or ConvexMpc) → a plan tagged with its tick.
// No DDS here: main.cpp translates messages to these structs (plan_messages.hpp) and back.
//
// Timing: one plan on every tick that is a multiple of mpc_period_ticks (or the first tick after a missed one; a
// repeated tick that produced no plan the first time is planned again);
// controller time t = tick / control_rate_hz. Other ticks produce no plan.
// Behaviour without input: no body state yet (or an invalid one) → no plan, or the shifted previous plan flagged
// degraded once one exists. No command yet → stand, holding the measured pose. A failed solve (planner status not
// kOk) or a late one (> late_solve_ms) → the previous plan shifted by the elapsed MPC steps, flagged degraded
// (never garbage); before any good plan a failed solve produces no plan.
// A tick lower than the last planned one (simulator reset) starts over as after construction.
// Step() neither throws nor allocates after warm-up (each QP size met once).
#include <array>
#include <string>
#include <cstdint>
#include <memory>

#include <Eigen/Dense>

#include "common/gait/footstep_planner.hpp"
#include "common/gait/gait_scheduler.hpp"
#include "common/mpc/heuristics.hpp"
#include "common/mpc/planner_interface.hpp"
#include "common/qp/problem.hpp"
#include "services/mpc_planner/planner_config.hpp"

namespace tvmpc::planner {

using mpc::kMaxHorizon;
using mpc::kNumLegs;

// What the command asks of the planner (HighCmd_.mode, grouped).
enum class CommandMode {
  kIdle,        // passive, damping, lie down: plan a stand holding the measured pose
  kStand,       // stand up, balance, recovery stand: stand gait at the commanded height and roll/pitch
  kLocomotion,  // the commanded gait and velocity
  kLeap,        // stand until the trigger, then the leap (hold, flight, landing) and stand
};
// Body alignment of the reference (HighCmd_.terrain_mode).
enum class AlignmentMode { kLevel, kPlane };

struct BodyInput {
  bool valid = false;  // false: no estimate, or estimator status not ok
  std::uint64_t tick = 0;
  std::uint64_t stamp_ns = 0;
  mpc::MeasuredState state;
  std::array<Eigen::Vector3d, kNumLegs> foot_position_world{};
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();  // estimator plane {p : n·p = offset}
  double plane_offset_m = 0;
  double plane_quality = 0;
};

struct LeapInput {
  Eigen::Vector3d target_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond target_orientation = Eigen::Quaterniond::Identity();
  double lift_off_after_s = 0.2;  // from the trigger
  double land_after_s = 0.5;      // from the trigger
  bool trigger = false;
};

struct CommandInput {
  bool valid = false;  // false before the first command
  std::uint64_t sequence = 0;
  CommandMode mode = CommandMode::kIdle;
  gait::GaitType gait = gait::GaitType::kStand;
  Eigen::Vector3d velocity_body = Eigen::Vector3d::Zero();  // [m/s], z ignored
  double yaw_rate_radps = 0;
  double body_height_m = 0;  // ≤ 0: config default
  double roll_rad = 0;
  double pitch_rad = 0;
  AlignmentMode alignment = AlignmentMode::kLevel;
  LeapInput leap;
};

struct TerrainInput {
  bool valid = false;  // false before the first Terrain_
  std::array<gait::TerrainPlane, kNumLegs> leg_planes{};  // plane under each leg (FR FL HR HL), with its μ
  // Every plane of the description (Terrain_.planes[0..num_planes)), with its μ.
  std::array<gait::TerrainPlane, kNumLegs> planes{};
  int num_planes = 0;
  // Surfaces of limited extent (steps, leap platform): a stance foot's plane is the description's plane it
  // stands on (nearest to the foot), not leg_plane_index, which holds for the start only.
  bool planes_by_foot = false;
};

struct Inputs {
  std::uint64_t tick = 0;
  BodyInput body;
  CommandInput command;
  TerrainInput terrain;
};

// The published plan (MpcPlan_ content).
struct Plan {
  std::uint64_t tick = 0;
  std::uint64_t stamp_ns = 0;
  double dt_s = 0;
  int horizon = 0;
  std::array<mpc::Input, kMaxHorizon> forces{};
  std::array<mpc::State, kMaxHorizon + 1> predicted{};
  std::array<std::array<bool, kNumLegs>, kMaxHorizon> contact{};
  std::array<Eigen::Vector3d, kNumLegs> footholds{};
  std::array<double, kNumLegs> phase{};
  std::array<double, kNumLegs> swing_duration_s{};   // current or next; −1 when none within the lookahead
  std::array<double, kNumLegs> stance_duration_s{};  // current or next; −1 when it does not end
  std::array<bool, kNumLegs> in_swing{};
  std::array<Eigen::Matrix3d, kNumLegs> plane_rotations{};
  std::array<double, kNumLegs> friction_mu{};  // Coulomb μ of each foot's plane (the terrain's)
  PlannerChoice planner = PlannerChoice::kTvMpc;
  int iterations = 0;
  double solve_time_us = 0;
  int status = 0;  // mpc::PlannerStatus of the solve (0 = ok)
  bool degraded = false;
};

struct Outputs {
  bool plan_ready = false;  // a plan for inputs.tick is in `plan`
  Plan plan;
  bool solved = false;      // a solve ran on this tick (its raw status in plan.status)
  bool leap_rejected = false;  // a leap trigger this tick could not be scheduled
};

class PlannerCore {
 public:
  explicit PlannerCore(const PlannerConfig& config);  // builds the chosen planner; throws on a bad config
  ~PlannerCore();

  void Step(const Inputs& inputs, Outputs* outputs);

  bool IsPlanTick(std::uint64_t tick) const;
  const PlannerConfig& config() const { return config_; }
  const char* planner_name() const;
  // Writes the (condensed) QP of the last solve as JSON, for --dump-qp; false before the first
  // solve. Diagnostic path: allocates, throws std::runtime_error naming the file on a write error.
  bool WriteLastQpJson(const std::string& path) const;
  const gait::GaitScheduler* scheduler() const { return scheduler_.get(); }
  const mpc::PlannerInput& planner_input() const { return planner_input_; }  // the last solve's (tests)
  int degraded_count() const { return degraded_count_; }
  int solve_count() const { return solve_count_; }

 private:
  double TimeOf(std::uint64_t tick) const { return static_cast<double>(tick) / config_.control_rate_hz; }
  void PlanTick(const Inputs& in, Outputs* out);
  void UpdateGait(const Inputs& in, double now, Outputs* out);
  void UpdatePlanes(const Inputs& in, double now);
  void StartLeapLanding(const Inputs& in);
  void FillHeuristic(const Inputs& in, double now);
  // Advances desired_position_ by the commanded velocity since the last call and clamps it to measured ± error.
  Eigen::Vector3d DesiredPosition(const Eigen::Vector3d& velocity_world, const Eigen::Vector3d& measured, double now);
  bool PublishShifted(std::uint64_t tick, std::uint64_t stamp_ns, Outputs* out);
  void FillPlan(const Inputs& in, Plan* plan) const;

  PlannerConfig config_;
  std::unique_ptr<mpc::Planner> planner_;
  std::unique_ptr<gait::GaitScheduler> scheduler_;
  mpc::PlannerInput planner_input_;
  mpc::PlannerOutput planner_output_;
  gait::FootPlan foot_plan_;
  std::array<gait::TerrainPlane, kNumLegs> planes_{};
  bool have_estimated_plane_ = false;
  bool have_planes_ = false;  // planes_ came from a Terrain_

  bool have_plan_ = false;
  Plan last_plan_;
  bool have_planned_tick_ = false;
  std::uint64_t last_planned_tick_ = 0;
  bool published_last_tick_ = false;  // the last planned tick produced a plan
  CommandMode last_mode_ = CommandMode::kIdle;
  bool have_mode_ = false;
  gait::GaitType requested_gait_ = gait::GaitType::kStand;
  // Pose held in stand / idle (captured on entering the mode).
  Eigen::Vector3d hold_position_ = Eigen::Vector3d::Zero();
  double hold_yaw_ = 0;
  // Walking: world desired position (max_position_error_m > 0), integrated from the command since the mode began.
  Eigen::Vector3d desired_position_ = Eigen::Vector3d::Zero();
  double desired_time_ = 0;
  // Leap in progress.
  bool leap_active_ = false;
  std::uint64_t leap_sequence_ = 0;
  bool leap_sequence_seen_ = false;
  double leap_trigger_time_ = 0;
  mpc::LeapPlan leap_plan_;
  gait::LandingOverride leap_landing_;  // footholds and plane under the leap target
  bool restart_next_ = true;
  int degraded_count_ = 0;
  int solve_count_ = 0;
};

}  // namespace tvmpc::planner
