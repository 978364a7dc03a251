#pragma once
// Test-only helpers for the MPC tests (the plant is common/mpc/srbm_integrator.hpp): a small
// contact schedule and foothold helper (stand, trot, leap; footholds under the hips projected on
// the terrain), and a closed-loop runner (MPC re-run every step, its first forces held over the
// step). Not product code: the real gait scheduler is common/gait.
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/mpc/heuristics.hpp"
#include "common/mpc/srbm.hpp"
#include "common/mpc/tv_mpc.hpp"

namespace tvmpc::mpc::testing {

// Base of test suites that run every test with both QP solvers (they solve the same QP to the same
// optimum): TEST_P(Suite, …) with class Suite : public BothSolvers {} and
// INSTANTIATE_TEST_SUITE_P(Solvers, Suite, kBothSolvers, SolverName).
class BothSolvers : public ::testing::TestWithParam<QpSolverKind> {
 protected:
  TvMpcConfig Config() const {
    TvMpcConfig config;
    config.qp_solver = GetParam();
    return config;
  }
};
inline const auto kBothSolvers =
    ::testing::Values(QpSolverKind::kDenseActiveSet, QpSolverKind::kRiccatiIpm);
inline std::string SolverName(const ::testing::TestParamInfo<QpSolverKind>& solver) {
  return ToString(solver.param);
}

// Hip positions in the body frame (FR, FL, HR, HL) with the footstep's lateral offset: (±0.19,
// ±0.114, 0).
const std::array<Eigen::Vector3d, kNumLegs>& NominalFootOffsets();

enum class TestPattern { kStand, kTrot, kLeap };

// Terrain under a foothold: plane at world point p at time t.
using TerrainLookup = std::function<TerrainPlane(const Eigen::Vector3d& p, double t)>;

struct TestGaitSpec {
  TestPattern pattern = TestPattern::kStand;
  double period_s = 0.26;  // trot cycle (10 MPC steps of 0.026 s), stance half of it
  double mu = 0.4;
  double fz_max_n = 120.0;
  TerrainLookup terrain;  // default: flat ground z = 0
  // Leap: all stance before lift_off_s, flight until landing_s, then stance at the target pose's
  // footholds.
  double lift_off_s = 0;
  double landing_s = 0;
  Eigen::Vector3d leap_target_position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond leap_target_orientation = Eigen::Quaterniond::Identity();
};

// Commanded body motion used to predict future footholds.
struct FootholdCommand {
  Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();
  double yaw_rate_rad_s = 0;
  BodyAlignment alignment = BodyAlignment::kLevel;
};

class TestGait {
 public:
  explicit TestGait(const TestGaitSpec& spec);
  bool InStance(int leg, double t) const;
  // Fills contacts, footholds, plane rotations, μ and f_z,max for steps k = 0..horizon−1 starting
  // at t_now (step k is judged at its midpoint). Feet in stance at t_now keep the foothold locked
  // when their stance began.
  void Fill(double t_now, const State& x_now, const FootholdCommand& command, int horizon,
            double dt_s, HorizonSchedule* schedule);

 private:
  Eigen::Vector3d PredictFoothold(int leg, double t_mid, double t_now, const State& x_now,
                                  const FootholdCommand& command) const;
  double StanceStart(int leg, double t) const;  // start of the stance interval containing t
  TestGaitSpec spec_;
  std::array<bool, kNumLegs> locked_{};
  std::array<double, kNumLegs> locked_start_{};
  std::array<Eigen::Vector3d, kNumLegs> locked_position_{};
};

struct ClosedLoopLog {
  std::vector<double> time;
  std::vector<State> state;
  std::vector<Input> force;
  std::vector<std::array<State, kMaxHorizon + 1>> predicted;  // the plan of each step
  double max_friction_violation_n =
      0;             // max over steps/feet of the violation of the plane's Coulomb cone or f_z bounds [N]
  int failures = 0;  // Updates that did not return kOk
  int total_qp_iterations = 0;
};

// Runs `steps` MPC periods from x0. `heuristic(t, x, input)` fills input->heuristic (and may set
// restart).
using HeuristicFiller = std::function<void(double t, const State& x, PlannerInput* input)>;
ClosedLoopLog RunClosedLoop(TvMpc* mpc, TestGait* gait, const FootholdCommand& command,
                            const State& x0, int steps, const HeuristicFiller& heuristic,
                            int substeps = 8);
// The same for any planner (e.g. the convex-MPC baseline), with its body, horizon and step given.
ClosedLoopLog RunClosedLoop(Planner* planner, const SrbmParams& params, int horizon, double dt_s,
                            TestGait* gait, const FootholdCommand& command, const State& x0,
                            int steps, const HeuristicFiller& heuristic, int substeps = 8);

// Level-ground trot at a commanded velocity and yaw rate from a standing start, stepped by hand
// (for tests that time or instrument single Updates): Prepare() fills the planner input for the
// current state, Advance() applies the first planned forces over one MPC step.
// A TV-MPC QP's data with every feature the QP has: steps with all-swing, partial and full
// stance (one flight step), planes tilted up to ~17° with μ in [0.1, 0.7], a spinning body off the
// reference. Seeded, so each (horizon, seed) is one fixed problem.
struct RandomQpFixture {
  SrbmParams params;
  HorizonSchedule schedule;
  State x0;
  std::array<State, kMaxHorizon + 1> x_lin;
  std::array<State, kMaxHorizon + 1> x_ref;
  State weights;
  double force_weight = 1e-4;
};
RandomQpFixture MakeRandomQpFixture(int horizon, unsigned seed);

class TrotDriver {
 public:
  TrotDriver(const SrbmParams& params, int horizon, double dt_s,
             const Eigen::Vector3d& velocity_world, double yaw_rate_rad_s);
  void Prepare(int step, PlannerInput* input);
  void Advance(const PlannerInput& input, const PlannerOutput& output);
  const State& state() const { return x_; }

 private:
  SrbmParams params_;
  int horizon_;
  double dt_s_;
  TestGait gait_;
  LocomotionCommand command_;
  FootholdCommand foothold_;
  State x_;
};

// Roll/pitch/yaw (ZYX) of a quaternion [rad].
Eigen::Vector3d RollPitchYaw(const Eigen::Vector4d& q);

}  // namespace tvmpc::mpc::testing
