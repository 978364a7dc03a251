// The whole planning chain in closed loop on the nonlinear SRBM (paper eq. 11, RK4): command → gait schedule →
// footholds → heuristic → MPC → first-step forces held for one MPC period. Feet touch down at the plan's footholds
// (massless legs). Trotting at 0.3 m/s from a stand, for both planners.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/config/yaml_config.hpp"
#include "common/mpc/srbm.hpp"
#include "common/mpc/srbm_integrator.hpp"
#include "services/mpc_planner/planner_core.hpp"

namespace tvmpc::planner {
namespace {

struct Outcome {
  double mean_speed_last_second = 0;
  double max_height_error = 0;
  double max_tilt = 0;
  int degraded = 0;
};

Outcome Trot(const std::string& planner) {
  const PlannerConfig cfg = LoadPlannerConfig(config::Node::FromString(
      "planner: " + planner + "\nhorizon: 10\nmpc_period_ticks: 13\nlate_solve_ms: 10000\n", "test.yaml"));
  PlannerCore core(cfg);
  const mpc::SrbmParams& body = cfg.tv_mpc.body;
  mpc::State x = mpc::MakeState(body, Eigen::Vector3d(0, 0, 0.29), Eigen::Vector3d::Zero(),
                                Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
  mpc::FootPositions feet;
  const double fx[4] = {0.19, 0.19, -0.19, -0.19}, fy[4] = {-0.11, 0.11, -0.11, 0.11};
  for (int leg = 0; leg < 4; ++leg) feet[static_cast<size_t>(leg)] = Eigen::Vector3d(fx[leg], fy[leg], 0);
  Outcome o;
  Outputs out;
  const int periods = 100;  // 2.6 s
  double x_at_last_second = 0;
  for (int k = 1; k <= periods; ++k) {
    Inputs in;
    in.tick = 13u * static_cast<unsigned>(k);
    in.body.valid = true;
    in.body.state.position_world = x.segment<3>(mpc::kPos);
    in.body.state.velocity_world = x.segment<3>(mpc::kVel);
    in.body.state.orientation = mpc::VectorToQuat(x.segment<4>(mpc::kQuat));
    in.body.state.omega_world = mpc::AngularVelocityWorld(body, x);
    in.body.foot_position_world = feet;
    in.command.valid = true;
    in.command.mode = CommandMode::kLocomotion;
    in.command.gait = gait::GaitType::kTrot;
    in.command.velocity_body = Eigen::Vector3d(0.3, 0, 0);
    core.Step(in, &out);
    if (!out.plan_ready) return o;
    o.degraded += out.plan.degraded ? 1 : 0;
    mpc::ContactFlags contact;
    for (int leg = 0; leg < 4; ++leg) contact[static_cast<size_t>(leg)] = out.plan.contact[0][static_cast<size_t>(leg)];
    x = mpc::IntegrateSrbm(body, x, out.plan.forces[0], feet, contact, cfg.dt_s(), 8);
    // Touchdowns at the start of the next step land at the plan's footholds.
    for (int leg = 0; leg < 4; ++leg) {
      const auto l = static_cast<size_t>(leg);
      if (out.plan.contact[1][l] && !out.plan.contact[0][l]) feet[l] = out.plan.footholds[l];
    }
    if (k == periods - 38) x_at_last_second = x(0);
    const Eigen::Matrix3d R = mpc::VectorToQuat(x.segment<4>(mpc::kQuat)).toRotationMatrix();
    o.max_tilt = std::max(o.max_tilt, std::acos(std::clamp(R(2, 2), -1.0, 1.0)));
    o.max_height_error = std::max(o.max_height_error, std::abs(x(2) - 0.29));
  }
  o.mean_speed_last_second = (x(0) - x_at_last_second) / (38 * cfg.dt_s());
  std::printf("%s: speed over the last second %.3f m/s, max |z − 0.29| %.4f m, max tilt %.4f rad, degraded %d\n",
              planner.c_str(), o.mean_speed_last_second, o.max_height_error, o.max_tilt, o.degraded);
  return o;
}

TEST(PlannerClosedLoop, TrotsAtTheCommandedSpeed) {
  for (const char* planner : {"tv_mpc", "convex_mpc"}) {
    const Outcome o = Trot(planner);
    EXPECT_EQ(o.degraded, 0) << planner;
    EXPECT_NEAR(o.mean_speed_last_second, 0.3, 0.05) << planner;
    EXPECT_LT(o.max_height_error, 0.03) << planner;
    EXPECT_LT(o.max_tilt, 0.12) << planner;
  }
}

}  // namespace
}  // namespace tvmpc::planner
