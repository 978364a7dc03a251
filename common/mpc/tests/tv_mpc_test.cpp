// The iteration rule of TvMpc (eq. 19), the reference_blend option, restarts and input rejection.
#include "common/mpc/tv_mpc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <string>

#include <gtest/gtest.h>

#include "common/mpc/tests/test_support.hpp"

namespace tvmpc::mpc {
namespace {

State Normalized(State x, const Eigen::Vector4d& hemisphere) {
  NormalizeQuaternionInto(hemisphere, &x);
  return x;
}

// Every test runs with both QP solvers.
class TvMpcBothSolvers : public testing::BothSolvers {};

TEST_P(TvMpcBothSolvers, LinearizesAroundThePreviousPredictionShiftedByOneStepWithAHeuristicTail) {
  TvMpcConfig config = Config();
  TvMpc mpc(config);
  const int N = config.horizon;
  testing::TrotDriver driver(config.body, N, config.dt_s, Eigen::Vector3d(0.4, 0, 0), 1.0);
  PlannerInput input;
  PlannerOutput output;
  driver.Prepare(0, &input);
  ASSERT_EQ(mpc.Update(input, &output), PlannerStatus::kOk);
  EXPECT_TRUE(mpc.last_update_restarted());
  for (int n = 0; n <= N; ++n) {  // first call: the heuristic is the linearization point
    EXPECT_LT((mpc.linearization()[n] - input.heuristic[n]).norm(), 1e-12) << n;
  }
  const PlannerOutput previous = output;
  driver.Advance(input, output);
  driver.Prepare(1, &input);
  ASSERT_EQ(mpc.Update(input, &output), PlannerStatus::kOk);
  EXPECT_FALSE(mpc.last_update_restarted());
  for (int n = 0; n < N; ++n) {
    const State expected =
        Normalized(previous.predicted[n + 1], mpc.linearization()[n].segment<4>(kQuat));
    EXPECT_LT((mpc.linearization()[n] - expected).norm(), 1e-12) << n;
    EXPECT_NEAR(mpc.linearization()[n].segment<4>(kQuat).norm(), 1.0, 1e-12);
    // The paper's rule: the tracking reference is the linearization point.
    EXPECT_LT((mpc.reference()[n] - mpc.linearization()[n]).norm(), 1e-15) << n;
  }
  EXPECT_LT((mpc.linearization()[N] - input.heuristic[N]).norm(), 1e-12);
  // restart = true goes back to the heuristic.
  driver.Advance(input, output);
  driver.Prepare(2, &input);
  input.restart = true;
  ASSERT_EQ(mpc.Update(input, &output), PlannerStatus::kOk);
  EXPECT_TRUE(mpc.last_update_restarted());
  EXPECT_LT((mpc.linearization()[3] - input.heuristic[3]).norm(), 1e-12);
}

TEST_P(TvMpcBothSolvers, ReferenceBlendOneTracksTheHeuristic) {
  TvMpcConfig config = Config();
  config.reference_blend = 1.0;
  TvMpc mpc(config);
  testing::TrotDriver driver(config.body, config.horizon, config.dt_s, Eigen::Vector3d(0.4, 0, 0),
                             1.0);
  PlannerInput input;
  PlannerOutput output;
  for (int step = 0; step < 3; ++step) {
    driver.Prepare(step, &input);
    ASSERT_EQ(mpc.Update(input, &output), PlannerStatus::kOk);
    driver.Advance(input, output);
  }
  for (int n = 1; n <= config.horizon; ++n) {
    const State h = Normalized(input.heuristic[n], mpc.reference()[n].segment<4>(kQuat));
    EXPECT_LT((mpc.reference()[n] - h).norm(), 1e-12) << n;
  }
  EXPECT_GT((mpc.reference()[2] - mpc.linearization()[2]).norm(), 1e-6);  // not the paper's rule
}

// Moving the whole problem (body, footholds, heuristic) by a constant offset moves the plan and changes
// no force: the QP is built about the measured CoM, so the cost on L2 does not grow with the distance
// from the world origin (it did: the trunk rose steadily in a forward trot in Simbody). Two iterations,
// so that the shifted previous prediction is covered too.
TEST_P(TvMpcBothSolvers, PlanIsInvariantUnderTranslatingTheWholeProblem) {
  TvMpcConfig config = Config();
  const double m = config.body.mass_kg;
  const Eigen::Vector3d offset(3.0, -2.0, 0.5);
  TvMpc here(config), there(config);
  testing::TrotDriver driver(config.body, config.horizon, config.dt_s, Eigen::Vector3d(0.5, 0.1, 0), 0.5);
  PlannerInput input;
  PlannerOutput out_here, out_there;
  for (int step = 0; step < 2; ++step) {
    driver.Prepare(step, &input);
    PlannerInput moved = input;
    moved.measured.position_world += offset;
    for (int k = 0; k < config.horizon; ++k) {
      for (auto& p : moved.schedule.foot_position_world[k]) p += offset;
    }
    for (int n = 0; n <= config.horizon; ++n) moved.heuristic[n] = ShiftOrigin(input.heuristic[n], -offset, m);
    ASSERT_EQ(here.Update(input, &out_here), PlannerStatus::kOk);
    ASSERT_EQ(there.Update(moved, &out_there), PlannerStatus::kOk);
    double worst_force = 0.0, worst_state = 0.0;
    for (int k = 0; k < config.horizon; ++k) {
      worst_force = std::max(worst_force, (out_here.forces[k] - out_there.forces[k]).cwiseAbs().maxCoeff());
    }
    for (int n = 0; n <= config.horizon; ++n) {
      const State back = ShiftOrigin(out_there.predicted[n], offset, m);
      worst_state = std::max(worst_state, (back - out_here.predicted[n]).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst_force, 1e-6) << "step " << step;  // forces of tens of N
    EXPECT_LT(worst_state, 1e-9) << "step " << step;
    driver.Advance(input, out_here);
  }
}

TEST_P(TvMpcBothSolvers, ShiftOriginRoundTripsAndMovesTheMomentumReferencePoint) {
  State x;
  x << 1.0, 2.0, 0.3, 0.5, -0.2, 0.1, 0.4, -0.7, 2.0, 1, 0, 0, 0;
  const Eigen::Vector3d o(0.5, -1.0, 0.2);
  const State y = ShiftOrigin(x, o, 9.0);
  EXPECT_LT((y.segment<3>(kPos) - (x.segment<3>(kPos) - o)).norm(), 1e-15);
  // L about o = L about 0 − m o × v.
  const Eigen::Vector3d v = x.segment<3>(kVel);
  EXPECT_LT((y.segment<3>(kMom) - (x.segment<3>(kMom) - 9.0 * o.cross(v))).norm(), 1e-14);
  EXPECT_LT((ShiftOrigin(y, -o, 9.0) - x).norm(), 1e-14);
}

TEST_P(TvMpcBothSolvers, RejectsInvalidInputWithoutThrowing) {
  TvMpcConfig config = Config();
  TvMpc mpc(config);
  testing::TrotDriver driver(config.body, config.horizon, config.dt_s, Eigen::Vector3d::Zero(), 0);
  PlannerInput good;
  PlannerOutput output;
  driver.Prepare(0, &good);
  PlannerInput bad = good;
  bad.schedule.horizon = config.horizon - 1;
  EXPECT_EQ(mpc.Update(bad, &output), PlannerStatus::kInvalidInput);
  EXPECT_EQ(output.status, PlannerStatus::kInvalidInput);
  bad = good;
  for (int leg = 0; leg < kNumLegs; ++leg) bad.schedule.in_contact[0][leg] = true;
  bad.schedule.mu[0][0] = 0.0;
  EXPECT_EQ(mpc.Update(bad, &output), PlannerStatus::kInvalidInput);
  bad = good;
  bad.measured.velocity_world.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(mpc.Update(bad, &output), PlannerStatus::kInvalidInput);
  bad = good;
  bad.heuristic[4](kPos) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(mpc.Update(bad, &output), PlannerStatus::kInvalidInput);
  for (int k = 0; k < config.horizon; ++k) EXPECT_EQ(output.forces[k].norm(), 0.0);
  EXPECT_EQ(mpc.Update(good, &output), PlannerStatus::kOk);
  EXPECT_GT(output.forces[0].norm(), 50.0);  // carries the weight
}

TEST_P(TvMpcBothSolvers, ConstructorRejectsBadConfig) {
  TvMpcConfig config = Config();
  config.horizon = 1;
  EXPECT_THROW(TvMpc{config}, std::invalid_argument);
  config = TvMpcConfig();
  config.friction_mu = -1;
  EXPECT_THROW(TvMpc{config}, std::invalid_argument);
  config = TvMpcConfig();
  config.weights.quaternion(2) = -1;
  EXPECT_THROW(TvMpc{config}, std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Solvers, TvMpcBothSolvers, testing::kBothSolvers, testing::SolverName);

}  // namespace
}  // namespace tvmpc::mpc
