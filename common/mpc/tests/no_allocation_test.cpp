// TvMpc::Update (linearize, discretize, condense, solve) and the heuristics allocate nothing after
// warm-up. Counted with tvmpc_allocation_counter: this thread's malloc-family calls (Eigen and
// operator new both end in malloc); under AddressSanitizer, which owns malloc, operator new only.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <utility>
#include <string>

#include <gtest/gtest.h>

#include "common/mpc/heuristics.hpp"
#include "common/mpc/srbm_integrator.hpp"
#include "common/mpc/tests/test_support.hpp"
#include "common/mpc/tv_mpc.hpp"
#include "common/service/allocation_counter.hpp"

namespace tvmpc::mpc {
namespace {

// Allocations so far by this thread (malloc family), or operator new calls where malloc is not counted.
int64_t Allocations() {
  const int64_t heap = ::tvmpc::testing::HeapAllocationCount();
  return heap >= 0 ? heap : ::tvmpc::testing::AllocationCount();
}

TEST(NoAllocation, UpdateAndHeuristicsAfterWarmUp) {
  // The counter works at all (so a zero below means something).
  const int64_t before_probe = Allocations();
  auto probe = std::make_unique<double[]>(8);
  ASSERT_GE(Allocations() - before_probe, 1);
  probe.reset();

  // Both QP solvers; the stage-wise one also at a long horizon.
  const std::pair<QpSolverKind, int> cases[] = {{QpSolverKind::kDenseActiveSet, 10},
                                                {QpSolverKind::kRiccatiIpm, 10},
                                                {QpSolverKind::kRiccatiIpm, 80}};
  for (const auto& [solver, horizon] : cases) {
    SCOPED_TRACE(std::string(ToString(solver)) + " N " + std::to_string(horizon));
    TvMpcConfig config;
    config.qp_solver = solver;
    config.horizon = horizon;
    TvMpc mpc(config);
    testing::TrotDriver driver(config.body, config.horizon, config.dt_s,
                               Eigen::Vector3d(0.5, 0, 0), 0.5);
    auto input = std::make_unique<PlannerInput>();
    auto output = std::make_unique<PlannerOutput>();
    int64_t in_update = 0;
    int64_t in_prepare = 0;  // the walking heuristic (eq. 30) and the test's schedule helper
    int ok = 0;
    for (int step = 0; step < 60; ++step) {
      const bool measure = step >= 20;  // warm-up: one gait cycle and more
      int64_t before = Allocations();
      driver.Prepare(step, input.get());
      if (measure) in_prepare += Allocations() - before;
      before = Allocations();
      const PlannerStatus status = mpc.Update(*input, output.get());
      if (measure) in_update += Allocations() - before;
      ok += status == PlannerStatus::kOk ? 1 : 0;
      driver.Advance(*input, *output);
    }
    EXPECT_EQ(ok, 60);
    EXPECT_EQ(in_prepare, 0) << "allocations in 40 heuristic/schedule fills after warm-up";
    EXPECT_EQ(in_update, 0) << "allocations in 40 updates after warm-up";
  }
}

TEST(NoAllocation, LinearizeDiscretizeCondenseAndRollout) {
  TvMpcConfig config;
  testing::TestGaitSpec spec;
  spec.pattern = testing::TestPattern::kTrot;
  testing::TestGait gait(spec);
  const State x = MakeState(config.body, Eigen::Vector3d(0, 0, 0.29), Eigen::Vector3d(0.3, 0, 0),
                            Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 0.5));
  HorizonSchedule schedule;
  gait.Fill(0.0, x, testing::FootholdCommand{}, config.horizon, config.dt_s, &schedule);
  Trajectory reference;
  WalkingHeuristic(config.body, MeasureSrbm(config.body, x), LocomotionCommand{},
                   TerrainPlane(), BodyAlignment::kLevel, config.horizon, config.dt_s, &reference);
  int n = 0;
  int m = 0;
  CondensedQpSize(schedule, &n, &m);
  qp::Problem problem;
  problem.Resize(n, m);
  auto workspace = std::make_unique<CondensedQpWorkspace>();
  std::array<Input, kMaxHorizon> forces;
  std::array<State, kMaxHorizon + 1> states;
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 20.0);
  const int64_t before = Allocations();
  const bool built =
      BuildCondensedQp(config.body, config.weights.StateDiagonal(), config.weights.force, schedule,
                       x, reference.data(), reference.data(), workspace.get(), &problem);
  RolloutCondensed(schedule, *workspace, x, u, forces.data(), states.data());
  const int64_t allocations = Allocations() - before;
  EXPECT_TRUE(built);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace tvmpc::mpc
