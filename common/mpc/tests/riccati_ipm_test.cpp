// The stage-wise interior-point solver against the condensed QP and the dense active-set solver:
// the same optimum on trot QPs at N = 10, 20, 40 and on random tilted-plane QPs with flight steps
// (cold and warm), the condensed QP's KKT conditions met by its forces and multipliers, and its
// failure modes.
#include "common/mpc/riccati_ipm.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "common/mpc/condensed_qp.hpp"
#include "common/mpc/tests/test_support.hpp"
#include "common/qp/kkt.hpp"

namespace tvmpc::mpc {
namespace {

constexpr double kSameOptimum = 1e-6;  // ‖u_ipm − u_dense‖∞ / max(1, ‖u_dense‖∞)
constexpr double kKktTolerance = 1e-6;

// One QP posed both ways: the condensed problem (for the active set and the KKT check) and the
// stage-wise view of the same model.
struct BothForms {
  std::unique_ptr<CondensedQpWorkspace> ws = std::make_unique<CondensedQpWorkspace>();
  qp::Problem problem;
  StageQp stage;
};

bool Pose(const SrbmParams& params, const HorizonSchedule& schedule, const State& x0,
          const State* x_lin, const State* x_ref, const State& weights, double force_weight,
          BothForms* out) {
  int n = 0;
  int m = 0;
  CondensedQpSize(schedule, &n, &m);
  out->problem.Resize(n, m);
  if (!BuildCondensedQp(params, weights, force_weight, schedule, x0, x_lin, x_ref, out->ws.get(),
                        &out->problem)) {
    return false;
  }
  out->stage.schedule = &schedule;
  out->stage.model = &out->ws->model;
  out->stage.x0 = x0;
  out->stage.x_ref = x_ref;
  out->stage.weights = weights;
  out->stage.force_weight = force_weight;
  return true;
}

// The fixture's QP posed both ways (the fixture must outlive the result: the stage view points
// into it).
bool PoseFixture(const testing::RandomQpFixture& f, BothForms* out) {
  return Pose(f.params, f.schedule, f.x0, f.x_lin.data(), f.x_ref.data(), f.weights, f.force_weight,
              out);
}

struct Comparison {
  double force_error = 0;
  qp::KktResiduals kkt;  // of (u_ipm, y_ipm) in the condensed QP
  qp::Result ipm;
  qp::Result dense;
};

Comparison Compare(BothForms* qp, RiccatiIpm* ipm, const Eigen::VectorXd* guess = nullptr) {
  Comparison c;
  qp::Solver dense(qp->problem.num_variables(), qp->problem.num_constraints());
  dense.Solve(qp->problem, &c.dense);
  ipm->Solve(qp->stage, guess, &c.ipm);
  if (c.ipm.x.size() == c.dense.x.size()) {
    c.force_error = (c.ipm.x - c.dense.x).cwiseAbs().maxCoeff() /
                    std::max(1.0, c.dense.x.cwiseAbs().maxCoeff());
    c.kkt = qp::ComputeKktResiduals(qp->problem, c.ipm.x, c.ipm.y, c.ipm.z);
  } else {
    c.force_error = INFINITY;
  }
  return c;
}

void ExpectSameOptimum(const Comparison& c, const std::string& where) {
  ASSERT_EQ(c.dense.status, qp::Status::kOptimal) << where;
  ASSERT_EQ(c.ipm.status, qp::Status::kOptimal)
      << where << ": " << qp::ToString(c.ipm.status) << " after " << c.ipm.iterations;
  EXPECT_LE(c.force_error, kSameOptimum) << where;
  // The KKT conditions of the condensed QP, judged by the independent check; stationarity is
  // relative to the gradient's size.
  const double g_scale = 1.0 + c.dense.x.cwiseAbs().maxCoeff();
  EXPECT_LE(c.kkt.primal, kKktTolerance) << where;
  EXPECT_LE(c.kkt.dual, kKktTolerance * g_scale) << where;
  EXPECT_LE(c.kkt.complementarity, kKktTolerance * g_scale) << where;
  EXPECT_NEAR(c.kkt.objective, c.dense.objective, 1e-9 * std::max(1.0, std::abs(c.dense.objective)))
      << where;
}

class TrotQps : public ::testing::TestWithParam<int> {};

// Along a closed-loop trot (0.5 m/s, 1 rad/s), every 7th update's QP: the interior point's forces
// equal the active set's to 1e-6 relative, and satisfy the condensed QP's KKT conditions.
TEST_P(TrotQps, SameOptimumAsTheCondensedActiveSet) {
  const int N = GetParam();
  TvMpcConfig config;
  config.horizon = N;
  TvMpc planner(config);
  testing::TrotDriver driver(config.body, N, config.dt_s, Eigen::Vector3d(0.5, 0, 0), 1.0);
  RiccatiIpm ipm(N);
  auto input = std::make_unique<PlannerInput>();
  auto output = std::make_unique<PlannerOutput>();
  double worst = 0;
  int polished = 0;
  int compared = 0;
  for (int step = 0; step < 60; ++step) {
    driver.Prepare(step, input.get());
    ASSERT_EQ(planner.Update(*input, output.get()), PlannerStatus::kOk);
    if (step % 7 == 3) {
      const State x0 =
          MakeState(config.body, input->measured.position_world, input->measured.velocity_world,
                    input->measured.orientation, input->measured.omega_world);
      BothForms qp;
      ASSERT_TRUE(Pose(config.body, input->schedule, x0, input->heuristic.data(),
                       input->heuristic.data(), config.weights.StateDiagonal(),
                       config.weights.force, &qp));
      const Comparison c = Compare(&qp, &ipm);
      ExpectSameOptimum(c, "step " + std::to_string(step));
      worst = std::max(worst, c.force_error);
      polished += ipm.last_polished() ? 1 : 0;
      ++compared;
    }
    driver.Advance(*input, *output);
  }
  std::printf("N = %d: worst relative force difference %.2e, %d of %d solves polished\n", N, worst,
              polished, compared);
}

INSTANTIATE_TEST_SUITE_P(Horizons, TrotQps, ::testing::Values(10, 20, 40));

// Random QPs with tilted planes, μ from 0.1 to 0.7, flight and four-foot steps, at horizons from 2
// to 60: the same optimum cold, and warm from the optimum itself and from a poor guess.
TEST(RiccatiIpm, RandomTiltedPlaneQpsHaveTheActiveSetsOptimumColdAndWarm) {
  RiccatiIpm ipm(60);
  for (int horizon : {2, 5, 20, 60}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const testing::RandomQpFixture f =
          testing::MakeRandomQpFixture(horizon, 100 * seed + horizon);
      BothForms qp;
      ASSERT_TRUE(PoseFixture(f, &qp));
      const std::string where = "N " + std::to_string(horizon) + " seed " + std::to_string(seed);
      const Comparison cold = Compare(&qp, &ipm);
      ExpectSameOptimum(cold, where + " cold");
      const Eigen::VectorXd at_optimum = cold.dense.x;
      ExpectSameOptimum(Compare(&qp, &ipm, &at_optimum), where + " warm at the optimum");
      const Eigen::VectorXd poor = Eigen::VectorXd::Constant(at_optimum.size(), 5.0);
      ExpectSameOptimum(Compare(&qp, &ipm, &poor), where + " warm from a poor guess");
    }
  }
}

// Without polishing the interior point alone still converges to the optimum (to its tolerance).
TEST(RiccatiIpm, InteriorPointAloneConvergesWhenPolishingIsOff) {
  RiccatiIpmSettings settings;
  settings.polish_mu = 0.0;
  RiccatiIpm ipm(20, settings);
  const testing::RandomQpFixture f = testing::MakeRandomQpFixture(20, 7);
  BothForms qp;
  ASSERT_TRUE(PoseFixture(f, &qp));
  const Comparison c = Compare(&qp, &ipm);
  EXPECT_FALSE(ipm.last_polished());
  ExpectSameOptimum(c, "unpolished");
  EXPECT_LE(c.ipm.complementarity, settings.tolerance);
  EXPECT_GT(c.ipm.iterations, 3);
}

// The solution's states are the dynamics rolled out from x0 with its forces.
TEST(RiccatiIpm, StatesAreTheRolloutOfTheForces) {
  RiccatiIpm ipm(12);
  const testing::RandomQpFixture f = testing::MakeRandomQpFixture(12, 3);
  BothForms qp;
  ASSERT_TRUE(PoseFixture(f, &qp));
  qp::Result result;
  ASSERT_EQ(ipm.Solve(qp.stage, nullptr, &result), qp::Status::kOptimal);
  std::array<Input, kMaxHorizon> forces;
  std::array<State, kMaxHorizon + 1> states;
  RolloutHorizon(f.schedule, qp.ws->model, f.x0, result.x, forces.data(), states.data());
  for (int k = 0; k <= 12; ++k) {
    EXPECT_LT((ipm.state(k) - states[k]).cwiseAbs().maxCoeff(), 1e-9) << "step " << k;
  }
}

TEST(RiccatiIpm, RejectsInvalidInputWithoutThrowing) {
  RiccatiIpm ipm(10);
  const testing::RandomQpFixture f = testing::MakeRandomQpFixture(10, 5);
  BothForms qp;
  ASSERT_TRUE(PoseFixture(f, &qp));
  qp::Result result;
  StageQp bad = qp.stage;
  bad.model = nullptr;
  EXPECT_EQ(ipm.Solve(bad, nullptr, &result), qp::Status::kInvalidInput);
  bad = qp.stage;
  bad.x0(3) = NAN;
  EXPECT_EQ(ipm.Solve(bad, nullptr, &result), qp::Status::kInvalidInput);
  bad = qp.stage;
  bad.force_weight = 0;
  EXPECT_EQ(ipm.Solve(bad, nullptr, &result), qp::Status::kInvalidInput);
  HorizonSchedule longer = f.schedule;
  longer.horizon = 11;  // more steps than the workspace and than the model
  bad = qp.stage;
  bad.schedule = &longer;
  EXPECT_EQ(ipm.Solve(bad, nullptr, &result), qp::Status::kInvalidInput);
  HorizonSchedule no_friction = f.schedule;
  for (auto& step : no_friction.mu) step.fill(0.0);
  bad = qp.stage;
  bad.schedule = &no_friction;
  EXPECT_EQ(ipm.Solve(bad, nullptr, &result), qp::Status::kInvalidInput);
  // And still solves the good problem afterwards.
  EXPECT_EQ(ipm.Solve(qp.stage, nullptr, &result), qp::Status::kOptimal);
}

TEST(RiccatiIpm, ConstructorRejectsBadSizesAndSettings) {
  EXPECT_THROW({ RiccatiIpm ipm(0); }, std::invalid_argument);
  EXPECT_THROW({ RiccatiIpm ipm(kMaxHorizon + 1); }, std::invalid_argument);
  RiccatiIpmSettings s;
  s.step_fraction = 1.0;
  EXPECT_THROW({ RiccatiIpm ipm(10, s); }, std::invalid_argument);
  s = RiccatiIpmSettings();
  s.acceptable_tolerance = s.tolerance / 10;
  EXPECT_THROW({ RiccatiIpm ipm(10, s); }, std::invalid_argument);
  EXPECT_NO_THROW({ RiccatiIpm ipm(kMaxHorizon); });
}

}  // namespace
}  // namespace tvmpc::mpc
