// Planner core on synthetic inputs: config loading and its errors, plan ticks, plan content (tick tag, contact
// schedule, forces only on stance feet), the degraded paths (invalid body state, failed solve), gait changes and
// leaps through the command, and both planners.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/config/yaml_config.hpp"
#include "services/mpc_planner/planner_config.hpp"
#include "services/mpc_planner/planner_core.hpp"

namespace tvmpc::planner {
namespace {

// Solves are not judged late unless a test asks for it (this machine is shared: timing is not the subject here).
std::string ConfigText(const std::string& planner, const std::string& extra = "", double late_solve_ms = 1e4) {
  return "planner: " + planner + "\nhorizon: 10\nmpc_period_ticks: 13\ncontrol_rate_hz: 500\nlate_solve_ms: " +
         std::to_string(late_solve_ms) + "\n" + extra;
}

PlannerConfig Load(const std::string& text, const std::vector<std::string>& sets = {}) {
  return LoadPlannerConfig(config::Node::FromString(text, "test.yaml", sets));
}

std::string ErrorOf(const std::string& text) {
  try {
    Load(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

Inputs StandingInputs(std::uint64_t tick) {
  Inputs in;
  in.tick = tick;
  in.body.valid = true;
  in.body.tick = tick;
  in.body.stamp_ns = tick * 2'000'000;
  in.body.state.position_world = Eigen::Vector3d(0, 0, 0.29);
  const double x[4] = {0.19, 0.19, -0.19, -0.19}, y[4] = {-0.11, 0.11, -0.11, 0.11};
  for (int leg = 0; leg < 4; ++leg) in.body.foot_position_world[static_cast<size_t>(leg)] = Eigen::Vector3d(x[leg], y[leg], 0);
  return in;
}

// Standing inputs with a trot command at 0.3 m/s forward.
Inputs TrotInputs(std::uint64_t tick) {
  Inputs in = StandingInputs(tick);
  in.command.valid = true;
  in.command.sequence = 1;
  in.command.mode = CommandMode::kLocomotion;
  in.command.gait = gait::GaitType::kTrot;
  in.command.velocity_body = Eigen::Vector3d(0.3, 0, 0);
  return in;
}

TEST(PlannerConfig, LoadsTheShippedFileAndDerivesDt) {
  const PlannerConfig c = LoadPlannerConfigFile(std::string(TVMPC_SOURCE_DIR) + "/configs/mpc_planner.yaml");
  EXPECT_EQ(c.planner, PlannerChoice::kTvMpc);
  EXPECT_NEAR(c.dt_s(), 0.026, 1e-12);
  EXPECT_EQ(c.tv_mpc.horizon, 10);
  EXPECT_NEAR(c.tv_mpc.dt_s, 0.026, 1e-12);
  EXPECT_EQ(c.convex_mpc.horizon, 10);
  EXPECT_NEAR(c.convex_mpc.state_weights(5), 50.0, 1e-12);
  EXPECT_NEAR(c.convex_mpc.body.mass_kg, c.tv_mpc.body.mass_kg, 1e-12);
}

TEST(PlannerConfig, ErrorsNameFileAndKey) {
  std::string e = ErrorOf(ConfigText("tv_mpc", "initial_gait: canter\n"));
  EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("initial_gait"), std::string::npos) << e;
  e = ErrorOf("planner: tv_mpc\nhorizon: 1\n");
  EXPECT_NE(e.find("horizon"), std::string::npos) << e;
  e = ErrorOf(ConfigText("tv_mpc", "friction_mu: 0\n"));
  EXPECT_NE(e.find("friction_mu"), std::string::npos) << e;
  e = ErrorOf(ConfigText("simplex"));
  EXPECT_NE(e.find("planner"), std::string::npos) << e;
  e = ErrorOf(ConfigText("tv_mpc", "tv_mpc:\n  horizon: 12\n"));
  EXPECT_NE(e.find("tv_mpc.horizon"), std::string::npos) << e;
  e = ErrorOf(ConfigText("tv_mpc", "swing_hieght_m: 0.1\n"));
  EXPECT_NE(e.find("swing_hieght_m"), std::string::npos) << e;
  e = ErrorOf(ConfigText("convex_mpc", "convex_mpc:\n  state_weights: [1, 2]\n"));
  EXPECT_NE(e.find("convex_mpc.state_weights"), std::string::npos) << e;
}

class PlannerCoreBoth : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerCoreBoth, PlansOnPlanTicksTaggedWithTheTick) {
  PlannerCore core(Load(ConfigText(GetParam())));
  Outputs out;
  int plans = 0;
  for (std::uint64_t tick = 1; tick <= 60; ++tick) {
    core.Step(StandingInputs(tick), &out);
    if (tick % 13 == 0) {
      ASSERT_TRUE(out.plan_ready) << tick;
      EXPECT_EQ(out.plan.tick, tick);
      EXPECT_EQ(out.plan.stamp_ns, tick * 2'000'000);
      EXPECT_FALSE(out.plan.degraded);
      EXPECT_EQ(out.plan.horizon, 10);
      EXPECT_NEAR(out.plan.dt_s, 0.026, 1e-12);
      // Standing still: all feet in stance, the weight shared, forces inside the pyramid.
      double fz = 0;
      for (int leg = 0; leg < 4; ++leg) {
        EXPECT_TRUE(out.plan.contact[0][static_cast<size_t>(leg)]);
        const Eigen::Vector3d f = out.plan.forces[0].segment<3>(3 * leg);
        EXPECT_LE(f.head<2>().norm(), 0.4 * std::sqrt(2.0) * f.z() + 1e-6);
        fz += f.z();
      }
      EXPECT_NEAR(fz, 9.0 * 9.81, 0.15 * 9.0 * 9.81);  // the weight, plus the baseline's end-of-horizon push
      ++plans;
    } else {
      EXPECT_FALSE(out.plan_ready) << tick;
    }
  }
  EXPECT_EQ(plans, 4);
  EXPECT_EQ(core.degraded_count(), 0);
}

TEST_P(PlannerCoreBoth, TrotCommandGivesSwingFeetNoForce) {
  PlannerCore core(Load(ConfigText(GetParam())));
  Outputs out;
  for (std::uint64_t k = 1; k <= 8; ++k) {
    core.Step(TrotInputs(13 * k), &out);
    ASSERT_TRUE(out.plan_ready);
  }
  EXPECT_EQ(core.scheduler()->GaitAt(8 * 0.026 + 1e-6), gait::GaitType::kTrot);
  int swing_steps = 0;
  for (int k = 0; k < out.plan.horizon; ++k) {
    for (int leg = 0; leg < 4; ++leg) {
      if (out.plan.contact[static_cast<size_t>(k)][static_cast<size_t>(leg)]) continue;
      ++swing_steps;
      EXPECT_EQ(out.plan.forces[static_cast<size_t>(k)].segment<3>(3 * leg), Eigen::Vector3d::Zero());
    }
  }
  EXPECT_EQ(swing_steps, 20) << "trot: two legs in swing at every step";
  // A swinging leg's foothold lies ahead of its hip (positive commanded velocity).
  for (int leg = 0; leg < 4; ++leg) {
    if (out.plan.in_swing[static_cast<size_t>(leg)]) {
      EXPECT_GT(out.plan.footholds[static_cast<size_t>(leg)].x() * (leg < 2 ? 1 : -1), leg < 2 ? 0.19 : -0.19);
      EXPECT_GT(out.plan.swing_duration_s[static_cast<size_t>(leg)], 0.0);
    }
  }
}

// max_position_error_m: the walking reference starts at a desired position integrated from the command, kept within
// the bound of the measured one. A robot commanded at 0.3 m/s that does not move: the reference starts 0.1 m ahead
// (the bound) after 1 s; with 0, at the measured position.
double ReferenceStartAheadOfAStuckRobot(double max_position_error_m) {
  PlannerCore core(Load(ConfigText("tv_mpc", "max_position_error_m: " + std::to_string(max_position_error_m) + "\n")));
  Outputs out;
  for (std::uint64_t k = 1; k <= 40; ++k) {
    core.Step(TrotInputs(13 * k), &out);
  }
  const mpc::State& start = core.planner_input().heuristic[0];
  EXPECT_NEAR(start(1), 0.0, 1e-9) << "no lateral offset";
  return start(0);
}

TEST(PlannerCore, WalkingReferenceRemembersTheCommandedPositionWithinTheBound) {
  EXPECT_NEAR(ReferenceStartAheadOfAStuckRobot(0.1), 0.1, 1e-9);
  EXPECT_NEAR(ReferenceStartAheadOfAStuckRobot(0.05), 0.05, 1e-9);
  EXPECT_NEAR(ReferenceStartAheadOfAStuckRobot(0.0), 0.0, 1e-9);
  EXPECT_NE(ErrorOf(ConfigText("tv_mpc", "max_position_error_m: -0.1\n")).find("max_position_error_m"),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Planners, PlannerCoreBoth, ::testing::Values("tv_mpc", "convex_mpc"));

TEST(PlannerCore, InvalidBodyStatePublishesShiftedPreviousPlanDegraded) {
  PlannerCore core(Load(ConfigText("convex_mpc")));
  Outputs out;
  Inputs in = StandingInputs(13);
  in.body.state.velocity_world = Eigen::Vector3d(0.2, 0, -0.1);  // a non-constant plan, to see the shift
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  const Plan good = out.plan;
  Inputs bad = StandingInputs(26);
  bad.body.state.position_world.x() = std::nan("");
  core.Step(bad, &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_TRUE(out.plan.degraded);
  EXPECT_EQ(out.plan.tick, 26u);
  for (int k = 0; k + 1 < good.horizon; ++k) {
    EXPECT_EQ(out.plan.forces[static_cast<size_t>(k)], good.forces[static_cast<size_t>(k + 1)]) << k;
  }
  EXPECT_EQ(out.plan.forces[9], good.forces[9]) << "the tail repeats the last step";
  EXPECT_EQ(out.plan.predicted[0], good.predicted[1]);
  EXPECT_TRUE(out.plan.predicted[10].allFinite());
  // Two MPC steps later (a missed tick in between): shifted by two more.
  bad.tick = bad.body.tick = 52;
  core.Step(bad, &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_EQ(out.plan.forces[0], good.forces[3]);
  EXPECT_EQ(core.degraded_count(), 2);
}

TEST(PlannerCore, NoPlanBeforeAnyGoodOne) {
  PlannerCore core(Load(ConfigText("tv_mpc")));
  Outputs out;
  Inputs in = StandingInputs(13);
  in.body.valid = false;
  core.Step(in, &out);
  EXPECT_FALSE(out.plan_ready);
  EXPECT_FALSE(out.solved);
}

TEST(PlannerCore, FailedSolvePublishesShiftedPlan) {
  // One QP iteration is enough while no friction constraint is active (level standing), not once the terrain's μ
  // is tiny: that solve stops at the iteration limit and must not be published.
  PlannerCore core(Load(ConfigText("convex_mpc", "convex_mpc:\n  qp_max_iterations: 1\n")));
  Outputs out;
  core.Step(StandingInputs(13), &out);
  ASSERT_TRUE(out.plan_ready);
  ASSERT_FALSE(out.plan.degraded);
  const Plan good = out.plan;
  Inputs in = StandingInputs(26);
  in.body.state.velocity_world = Eigen::Vector3d(0.3, -0.2, 0);
  in.terrain.valid = true;
  for (auto& p : in.terrain.leg_planes) p.mu = 0.001;
  core.Step(in, &out);
  ASSERT_TRUE(out.solved);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_TRUE(out.plan.degraded);
  EXPECT_EQ(out.plan.status, static_cast<int>(mpc::PlannerStatus::kQpFailed));
  EXPECT_EQ(out.plan.tick, 26u);
  EXPECT_EQ(out.plan.forces[0], good.forces[1]);
  // A non-unit quaternion is rejected before any solve: shifted again.
  in = StandingInputs(39);
  in.body.state.orientation.coeffs() *= 2.0;
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_FALSE(out.solved);
  EXPECT_TRUE(out.plan.degraded);
  EXPECT_EQ(out.plan.forces[0], good.forces[2]);
}

TEST(PlannerCore, TickGoingBackwardsStartsOver) {
  PlannerCore core(Load(ConfigText("convex_mpc")));
  Outputs out;
  Inputs in = StandingInputs(1300);
  in.command.valid = true;
  in.command.mode = CommandMode::kLocomotion;
  in.command.gait = gait::GaitType::kBound;
  core.Step(in, &out);
  core.Step(StandingInputs(1313), &out);
  ASSERT_TRUE(out.plan_ready);
  // Reset: an invalid body state right after must not reuse the old plan.
  Inputs bad = StandingInputs(13);
  bad.body.valid = false;
  core.Step(bad, &out);
  EXPECT_FALSE(out.plan_ready);
  core.Step(StandingInputs(26), &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_EQ(out.plan.tick, 26u);
  EXPECT_FALSE(out.plan.degraded);
  EXPECT_EQ(core.scheduler()->GaitAt(26 / 500.0), gait::GaitType::kStand);
}

TEST(PlannerCore, PlanesFromTerrainOrFromTheEstimate) {
  const Eigen::Vector3d tilted = Eigen::Vector3d(-0.2, 0.0, 1.0).normalized();
  // Known terrain: a V with different planes per leg, each with its own μ.
  {
    PlannerCore core(Load(ConfigText("tv_mpc")));
    Inputs in = StandingInputs(13);
    in.terrain.valid = true;
    in.terrain.leg_planes[1].normal_world = tilted;
    in.terrain.leg_planes[2].normal_world = tilted;
    in.terrain.leg_planes[1].mu = 0.7;
    in.terrain.leg_planes[2].mu = 0.7;
    in.terrain.leg_planes[0].mu = 0.5;
    in.terrain.leg_planes[3].mu = 0.5;
    Outputs out;
    core.Step(in, &out);
    ASSERT_TRUE(out.plan_ready);
    EXPECT_NEAR((out.plan.plane_rotations[1].col(2) - tilted).norm(), 0, 1e-12);
    EXPECT_NEAR((out.plan.plane_rotations[0].col(2) - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
    // The plan carries each foot's true μ on to the WBC (one source: Terrain_).
    EXPECT_EQ(out.plan.friction_mu, (std::array<double, 4>{0.5, 0.7, 0.7, 0.5}));
  }
  // Estimated plane: used when its quality is high enough, ignored otherwise.
  PlannerCore core(Load(ConfigText("convex_mpc", "terrain_source: estimated\nmin_plane_quality: 0.5\n")));
  Inputs in = StandingInputs(13);
  in.body.plane_normal = tilted;
  in.body.plane_quality = 0.1;
  Outputs out;
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_NEAR((out.plan.plane_rotations[3].col(2) - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  in = StandingInputs(26);
  in.body.plane_normal = tilted;
  in.body.plane_quality = 0.9;
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR((out.plan.plane_rotations[static_cast<size_t>(leg)].col(2) - tilted).norm(), 0, 1e-12);
  }
  // No terrain published: friction_mu. With one: its μ, while the geometry stays the fit's.
  EXPECT_EQ(out.plan.friction_mu[0], 0.4);
  in = StandingInputs(39);
  in.body.plane_normal = tilted;
  in.body.plane_quality = 0.9;
  in.terrain.valid = true;
  for (auto& p : in.terrain.leg_planes) p.mu = 0.65;  // normal stays level: only μ may be taken
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  for (int leg = 0; leg < 4; ++leg) {
    const auto l = static_cast<size_t>(leg);
    EXPECT_NEAR((out.plan.plane_rotations[l].col(2) - tilted).norm(), 0, 1e-12);
    EXPECT_EQ(out.plan.friction_mu[l], 0.65);
  }
}

TEST(PlannerCore, LateSolveIsDegraded) {
  PlannerCore core(Load(ConfigText("tv_mpc", "", 1e-6)));
  Outputs out;
  core.Step(StandingInputs(13), &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_TRUE(out.plan.degraded) << "late, nothing older: the late plan itself, flagged";
  EXPECT_EQ(out.plan.status, 0);
  core.Step(StandingInputs(26), &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_TRUE(out.plan.degraded);
  EXPECT_EQ(out.plan.tick, 26u);
}

TEST(PlannerCore, LeapCommandSchedulesFlightAndRestarts) {
  PlannerCore core(Load(ConfigText("tv_mpc")));
  Outputs out;
  Inputs in = StandingInputs(13);
  in.command.valid = true;
  in.command.sequence = 5;
  in.command.mode = CommandMode::kLeap;
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  in = StandingInputs(26);
  in.command.valid = true;
  in.command.sequence = 6;
  in.command.mode = CommandMode::kLeap;
  in.command.leap.trigger = true;
  in.command.leap.lift_off_after_s = 0.104;
  in.command.leap.land_after_s = 0.26;
  in.command.leap.target_position = Eigen::Vector3d(0.3, 0, 0.29);
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_FALSE(out.leap_rejected);
  // Hold for 4 steps, flight for 6, then landing.
  for (int k = 0; k < 10; ++k) {
    for (int leg = 0; leg < 4; ++leg) EXPECT_EQ(out.plan.contact[static_cast<size_t>(k)][static_cast<size_t>(leg)], k < 4) << k;
  }
  for (int k = 4; k < 10; ++k) EXPECT_EQ(out.plan.forces[static_cast<size_t>(k)], mpc::Input::Zero());
  // Push-off: the hold forces accelerate the body forwards.
  double fx = 0;
  for (int leg = 0; leg < 4; ++leg) fx += out.plan.forces[0](3 * leg);
  EXPECT_GT(fx, 1.0);
  // The same trigger (same sequence) is not taken twice.
  in.tick = in.body.tick = 39;
  core.Step(in, &out);
  EXPECT_FALSE(out.leap_rejected);
}

// Leap onto a tilted platform (terrain kind leap: planes chosen by the feet): the landing footholds lie on the
// platform, the plane nearest below the target; once the feet stand on it, their planes are the platform's.
TEST(PlannerCore, LeapLandsOnThePlaneBelowTheTargetAndFeetThenTakeItsPlane) {
  PlannerCore core(Load(ConfigText("tv_mpc"), {"horizon=20"}));
  gait::TerrainPlane floor, platform;
  platform.point_world = Eigen::Vector3d(0.5, 0, 0.2);
  platform.normal_world = Eigen::Vector3d(-0.342020, 0, 0.939693);
  platform.mu = 0.6;
  auto with_terrain = [&](Inputs in) {
    in.terrain.valid = true;
    in.terrain.planes_by_foot = true;
    in.terrain.num_planes = 2;
    in.terrain.planes[0] = floor;
    in.terrain.planes[1] = platform;
    for (auto& p : in.terrain.leg_planes) p = floor;
    in.command.valid = true;
    in.command.mode = CommandMode::kLeap;
    return in;
  };
  auto normal_of = [](const Plan& plan, int leg) { return Eigen::Vector3d(plan.plane_rotations[static_cast<size_t>(leg)].col(2)); };
  Outputs out;
  Inputs in = with_terrain(StandingInputs(13));
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  for (int leg = 0; leg < 4; ++leg) {  // standing on the floor: the floor, although the platform plane is near
    EXPECT_NEAR((normal_of(out.plan, leg) - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12) << leg;
  }
  in = with_terrain(StandingInputs(26));
  in.command.sequence = 2;
  in.command.leap.trigger = true;
  in.command.leap.lift_off_after_s = 0.104;
  in.command.leap.land_after_s = 0.364;
  const Eigen::Vector3d target = platform.point_world + 0.29 * platform.normal_world;
  in.command.leap.target_position = target;
  in.command.leap.target_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-0.349066, Eigen::Vector3d::UnitY()));
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  ASSERT_FALSE(out.leap_rejected);
  std::array<Eigen::Vector3d, 4> landing{};
  for (int leg = 0; leg < 4; ++leg) {
    landing[static_cast<size_t>(leg)] = out.plan.footholds[static_cast<size_t>(leg)];
    EXPECT_NEAR(gait::DistanceAbovePlane(platform, landing[static_cast<size_t>(leg)]), 0.0, 1e-9) << leg;
  }
  EXPECT_GT(landing[2].x(), 0.25) << "hind feet land on the platform, past its front edge";
  // After the landing (0.416 s) the feet stand on the platform: their planes follow.
  in = with_terrain(StandingInputs(260));
  in.command.sequence = 2;
  in.command.leap = Inputs{}.command.leap;
  in.body.state.position_world = target;
  in.body.state.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-0.349066, Eigen::Vector3d::UnitY()));
  for (int leg = 0; leg < 4; ++leg) {
    in.body.foot_position_world[static_cast<size_t>(leg)] = landing[static_cast<size_t>(leg)] + 0.02 * platform.normal_world;
  }
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR((normal_of(out.plan, leg) - platform.normal_world).norm(), 0, 1e-6) << leg;
  }
}

// The lockstep simulator repeats LowState_ 0 until a controller answers; the estimator's first answer is
// `initializing` (no plan: nothing to shift), a later one is ok: that repeat of tick 0 gets its plan.
TEST(PlannerCore, ATickWithoutAPlanIsPlannedWhenItComesAgain) {
  PlannerCore core(Load(ConfigText("tv_mpc")));
  Outputs out;
  Inputs in = StandingInputs(0);
  in.body.valid = false;
  core.Step(in, &out);
  EXPECT_FALSE(out.plan_ready);
  in.body.valid = true;
  core.Step(in, &out);
  ASSERT_TRUE(out.plan_ready);
  EXPECT_EQ(out.plan.tick, 0u);
  core.Step(in, &out);
  EXPECT_FALSE(out.plan_ready) << "a tick with a plan is not planned twice";
}

}  // namespace
}  // namespace tvmpc::planner
