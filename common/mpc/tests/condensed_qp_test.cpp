// Condensing (eq. 24–28) against the cost it stands for, the friction rows (eq. 15–16) against
// plane-frame forces, and the solved QP against an independent KKT check.
#include "common/mpc/condensed_qp.hpp"

#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "common/math/friction_pyramid.hpp"
#include "common/mpc/tests/test_support.hpp"
#include "common/mpc/tv_mpc.hpp"
#include "common/qp/kkt.hpp"
#include "common/qp/problem_io.hpp"
#include "common/qp/solver.hpp"

namespace tvmpc::mpc {
namespace {

using Fixture = testing::RandomQpFixture;

Fixture MakeFixture(int horizon, unsigned seed) { return testing::MakeRandomQpFixture(horizon, seed); }

double TrueCost(const Fixture& f, const CondensedQpWorkspace& ws, const Eigen::VectorXd& U) {
  std::array<Input, kMaxHorizon> forces;
  std::array<State, kMaxHorizon + 1> states;
  RolloutCondensed(f.schedule, ws, f.x0, U, forces.data(), states.data());
  double J = 0;
  for (int i = 1; i <= f.schedule.horizon; ++i) {
    const State e = states[i] - f.x_ref[i];
    J += e.dot(f.weights.asDiagonal() * e);
  }
  return J + f.force_weight * U.squaredNorm();
}

// Sizes `problem` for the fixture's schedule and builds it.
bool Build(const Fixture& f, CondensedQpWorkspace* ws, qp::Problem* problem) {
  int n = 0;
  int m = 0;
  CondensedQpSize(f.schedule, &n, &m);
  problem->Resize(n, m);
  return BuildCondensedQp(f.params, f.weights, f.force_weight, f.schedule, f.x0, f.x_lin.data(),
                          f.x_ref.data(), ws, problem);
}

TEST(CondensedQp, HessianAndGradientReproduceTheTrajectoryCost) {
  for (int horizon : {2, 5, 12}) {
    Fixture f = MakeFixture(horizon, 10 + horizon);
    qp::Problem problem;
    CondensedQpWorkspace ws;
    ASSERT_TRUE(Build(f, &ws, &problem));
    const int n = problem.num_variables();
    EXPECT_LT((problem.H - problem.H.transpose()).cwiseAbs().maxCoeff(),
              1e-9 * problem.H.cwiseAbs().maxCoeff());
    const double J0 = TrueCost(f, ws, Eigen::VectorXd::Zero(n));
    std::mt19937 rng(horizon);
    std::normal_distribution<double> nd(0.0, 30.0);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd U(n);
      for (int i = 0; i < n; ++i) U(i) = nd(rng);
      const double quad = 0.5 * U.dot(problem.H * U) + problem.g.dot(U);
      const double truth = TrueCost(f, ws, U) - J0;
      EXPECT_NEAR(quad, truth, 1e-8 * std::max(1.0, std::abs(truth))) << "horizon " << horizon;
    }
  }
}

TEST(CondensedQp, SizeCountsOnlyStanceFeet) {
  Fixture f = MakeFixture(6, 3);
  int stance = 0;
  for (int k = 0; k < 6; ++k)
    for (int leg = 0; leg < kNumLegs; ++leg) stance += f.schedule.in_contact[k][leg] ? 1 : 0;
  int n = 0;
  int m = 0;
  CondensedQpSize(f.schedule, &n, &m);
  EXPECT_EQ(n, 3 * stance);
  EXPECT_EQ(m, kRowsPerFoot * stance);
  EXPECT_LT(n, kInputSize * 6);
  qp::Problem wrong;
  wrong.Resize(n + 3, m);
  CondensedQpWorkspace ws;
  EXPECT_FALSE(BuildCondensedQp(f.params, f.weights, f.force_weight, f.schedule, f.x0,
                                f.x_lin.data(), f.x_ref.data(), &ws, &wrong));
}

TEST(CondensedQp, SolutionSatisfiesKktAndPlaneFrictionPyramids) {
  Fixture f = MakeFixture(10, 42);
  qp::Problem problem;
  CondensedQpWorkspace ws;
  ASSERT_TRUE(Build(f, &ws, &problem));
  const int n = problem.num_variables();
  qp::Solver solver(n, problem.num_constraints());
  qp::Result result;
  ASSERT_EQ(solver.Solve(problem, &result), qp::Status::kOptimal);
  const qp::KktResiduals kkt = qp::ComputeKktResiduals(problem, result.x, result.y, result.z);
  const double scale = std::max(1.0, problem.H.cwiseAbs().maxCoeff());
  EXPECT_LT(kkt.primal, 1e-7);
  EXPECT_LT(kkt.dual, 1e-7 * scale);
  EXPECT_LT(kkt.complementarity, 1e-6 * scale);
  // Pyramids in each foot's plane frame.
  std::array<Input, kMaxHorizon> forces;
  std::array<State, kMaxHorizon + 1> states;
  RolloutCondensed(f.schedule, ws, f.x0, result.x.head(n), forces.data(), states.data());
  int active = 0;
  for (int k = 0; k < f.schedule.horizon; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const Eigen::Vector3d fw = forces[k].segment<3>(3 * leg);
      if (!f.schedule.in_contact[k][leg]) {
        EXPECT_EQ(fw.norm(), 0.0);
        continue;
      }
      const Eigen::Matrix3d& R = f.schedule.plane_rotation[k][leg];
      const Eigen::Vector3d p = R.transpose() * fw;
      const double mu = f.schedule.mu[k][leg];
      // Inside the true Coulomb cone of the foot's plane (the pyramid is inscribed in it).
      EXPECT_LE(math::CoulombConeViolation(R, mu, fw), 1e-6);
      EXPECT_GE(p.z(), -1e-6);
      EXPECT_LE(p.z(), f.schedule.fz_max_n[k][leg] + 1e-6);
      std::array<Eigen::RowVector3d, math::kFrictionFaces> faces;
      math::FrictionFaceRows(R, mu, &faces);
      for (const auto& a : faces) {
        EXPECT_LE(a.dot(fw.transpose()), 1e-6);
        if (a.dot(fw.transpose()) > -1e-6) ++active;
      }
    }
  }
  RecordProperty("active_pyramid_faces", std::to_string(active));
}

// The friction rows are the inscribed pyramid of each stance foot's plane: 8 face rows a_i · f ≤ 0
// and the normal-force row 0 ≤ n · f ≤ f_z,max, in leg order, one block of kRowsPerFoot per foot.
TEST(CondensedQp, FrictionRowsAreTheInscribedPyramidOfEachFootPlane) {
  Fixture f = MakeFixture(6, 5);
  qp::Problem problem;
  CondensedQpWorkspace ws;
  ASSERT_TRUE(Build(f, &ws, &problem));
  for (int k = 0; k < f.schedule.horizon; ++k) {
    int var = ws.model.var_offset[k];
    int row = ws.model.row_offset[k];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!f.schedule.in_contact[k][leg]) continue;
      const Eigen::Matrix3d& R = f.schedule.plane_rotation[k][leg];
      std::array<Eigen::RowVector3d, math::kFrictionFaces> faces;
      math::FrictionFaceRows(R, f.schedule.mu[k][leg], &faces);
      for (int i = 0; i < math::kFrictionFaces; ++i) {
        EXPECT_NEAR((problem.A.block<1, 3>(row + i, var) - faces[static_cast<size_t>(i)]).norm(), 0, 1e-15);
        EXPECT_EQ(problem.ubA(row + i), 0.0);
        EXPECT_LE(problem.lbA(row + i), -qp::kInfinity);
      }
      EXPECT_NEAR((problem.A.block<1, 3>(row + math::kFrictionFaces, var) - R.col(2).transpose()).norm(), 0, 1e-15);
      EXPECT_EQ(problem.lbA(row + math::kFrictionFaces), 0.0);
      EXPECT_EQ(problem.ubA(row + math::kFrictionFaces), f.schedule.fz_max_n[k][leg]);
      // Nothing else of the row block touches other variables.
      EXPECT_EQ(problem.A.block(row, 0, kRowsPerFoot, var).norm(), 0.0);
      var += 3;
      row += kRowsPerFoot;
    }
  }
}

TEST(TvMpc, DumpsTheLastQpAsJsonThatReadsBackIdentically) {
  for (QpSolverKind solver : {QpSolverKind::kDenseActiveSet, QpSolverKind::kRiccatiIpm}) {
    SCOPED_TRACE(ToString(solver));
    TvMpcConfig config;
    config.qp_solver = solver;
    TvMpc mpc(config);
    EXPECT_THROW(WriteLastQpJson(mpc, "/tmp/never_written.json"), std::runtime_error);
    testing::TrotDriver driver(config.body, config.horizon, config.dt_s,
                               Eigen::Vector3d(0.3, 0, 0), 0.0);
    PlannerInput input;
    PlannerOutput output;
    driver.Prepare(0, &input);
    ASSERT_EQ(mpc.Update(input, &output), PlannerStatus::kOk);
    const std::string path = std::string(TVMPC_BINARY_DIR) + "/mpc_dump_test_qp.json";
    WriteLastQpJson(mpc, path);
    const qp::Problem back = qp::ReadProblemJson(path);
    qp::Problem p;
    ASSERT_TRUE(mpc.CondensedQpOfLastUpdate(&p));
    if (mpc.last_problem() != nullptr) {
      EXPECT_EQ((mpc.last_problem()->H - p.H).cwiseAbs().maxCoeff(), 0.0);
    }
    EXPECT_EQ(back.num_variables(), p.num_variables());
    EXPECT_EQ(back.num_constraints(), p.num_constraints());
    EXPECT_LT((back.H - p.H).cwiseAbs().maxCoeff(), 1e-9 * p.H.cwiseAbs().maxCoeff());
    EXPECT_LT((back.A - p.A).cwiseAbs().maxCoeff(), 1e-12);
    // The dumped QP's optimum is the plan's first forces.
    qp::Solver dense(p.num_variables(), p.num_constraints());
    qp::Result r;
    ASSERT_EQ(dense.Solve(back, &r), qp::Status::kOptimal);
    int var = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!input.schedule.in_contact[0][leg]) continue;
      EXPECT_LT((r.x.segment<3>(var) - output.forces[0].segment<3>(3 * leg)).norm(), 1e-4);
      var += 3;
    }
    std::remove(path.c_str());
  }
}

}  // namespace
}  // namespace tvmpc::mpc
