// KinWBC task priority: a lower task never disturbs a higher one, on random configurations.
#include <gtest/gtest.h>

#include <random>

#include "common/model/dynamics.hpp"
#include "common/wbc/kin_wbc.hpp"
#include "common/wbc/tests/wbc_test_support.hpp"

namespace tvmpc::wbc {
namespace {

struct Fixture {
  model::RobotData data;
  model::ConfigVector q;
  model::VelocityVector v;
  SpaceMatrix A_inv;
  TaskStack stack;
  KinWbcWorkspace ws;
};

WbcCommand RandomCommand(std::mt19937& rng, const std::array<bool, kNumLegs>& stance) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  WbcCommand c;
  c.stance = stance;
  c.body_position_W = Eigen::Vector3d(u(rng), u(rng), 0.3);
  c.body_velocity_W = Eigen::Vector3d(u(rng), u(rng), u(rng));
  c.body_acceleration_W = Eigen::Vector3d(u(rng), u(rng), u(rng));
  c.body_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized()));
  c.body_omega_W = Eigen::Vector3d(u(rng), u(rng), u(rng));
  c.body_alpha_W = Eigen::Vector3d(u(rng), u(rng), u(rng));
  for (int leg = 0; leg < kNumLegs; ++leg) {
    c.foot_position_W[static_cast<size_t>(leg)] = Eigen::Vector3d(u(rng), u(rng), 0.1 * u(rng));
    c.foot_velocity_W[static_cast<size_t>(leg)] = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.foot_acceleration_W[static_cast<size_t>(leg)] = Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  return c;
}

void Prepare(std::mt19937& rng, const std::array<bool, kNumLegs>& stance, Fixture* f, WbcCommand* cmd) {
  const auto& model = testing::TestModel();
  testing::RandomState(rng, 0.6, 0.5, 2.0, &f->q, &f->v);
  ASSERT_EQ(model::ComputeDynamics(model, f->data, f->q, f->v), model::ModelStatus::kOk);
  f->A_inv = f->data.M.inverse();
  *cmd = RandomCommand(rng, stance);
  BuildTaskStack(f->data, f->q, f->v, *cmd, WbcSettings{}, &f->stack);
}

// Every stance pattern from all-stance to flight, 50 random states each.
TEST(KinWbc, LowerTasksNeverDisturbHigherOnes) {
  std::mt19937 rng(42);
  double worst_pos = 0, worst_vel = 0, worst_acc = 0, worst_contact = 0;
  for (int pattern = 0; pattern < 16; ++pattern) {
    std::array<bool, kNumLegs> stance{};
    for (int leg = 0; leg < kNumLegs; ++leg) stance[static_cast<size_t>(leg)] = ((pattern >> leg) & 1) == 0;
    for (int trial = 0; trial < 50; ++trial) {
      Fixture f;
      WbcCommand cmd;
      Prepare(rng, stance, &f, &cmd);
      TaskPriorityResult full;
      SolveTaskPriority(f.stack, f.A_inv, 1e-10, f.ws, &full);
      // Contacts: feet do not move and do not accelerate under the joint-space commands.
      const int nc = f.stack.num_contact_rows;
      if (nc > 0) {
        const TaskMatrix Jc = f.stack.contact_J.topRows(nc);
        worst_contact = std::max(worst_contact, (Jc * full.qdot).cwiseAbs().maxCoeff());
        worst_contact = std::max(worst_contact, (Jc * full.delta_q).cwiseAbs().maxCoeff());
        worst_contact =
            std::max(worst_contact, (Jc * full.qddot + f.stack.contact_jdot_v.head(nc)).cwiseAbs().maxCoeff());
      }
      // Task i's result with tasks 0..i only equals, in task i's space, the result of the full stack.
      for (int i = 0; i < f.stack.num_tasks; ++i) {
        TaskPriorityResult partial;
        SolveTaskPriority(f.stack, f.A_inv, 1e-10, f.ws, &partial, i + 1);
        const auto& J = f.stack.tasks[static_cast<size_t>(i)].J;
        worst_pos = std::max(worst_pos, (J * (full.delta_q - partial.delta_q)).cwiseAbs().maxCoeff());
        worst_vel = std::max(worst_vel, (J * (full.qdot - partial.qdot)).cwiseAbs().maxCoeff());
        worst_acc = std::max(worst_acc, (J * (full.qddot - partial.qddot)).cwiseAbs().maxCoeff());
      }
    }
  }
  EXPECT_LT(worst_contact, 1e-8);
  EXPECT_LT(worst_pos, 1e-8);
  EXPECT_LT(worst_vel, 1e-8);
  EXPECT_LT(worst_acc, 1e-7);
}

// With all four feet down, orientation (3) + position (3) + contacts (12) use all 18 DoF: both
// trunk tasks are met exactly.
TEST(KinWbc, AllStanceMeetsBothTrunkTasksExactly) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    Fixture f;
    WbcCommand cmd;
    Prepare(rng, {true, true, true, true}, &f, &cmd);
    TaskPriorityResult r;
    SolveTaskPriority(f.stack, f.A_inv, 1e-10, f.ws, &r);
    for (int i = 0; i < 2; ++i) {
      const Task& t = f.stack.tasks[static_cast<size_t>(i)];
      EXPECT_LT((t.J * r.delta_q - t.error).norm(), 1e-8);
      EXPECT_LT((t.J * r.qdot - t.velocity_des).norm(), 1e-8);
      EXPECT_LT((t.J * r.qddot + t.jdot_v - t.acceleration_cmd).norm(), 1e-7);
    }
  }
}

// A swing foot task (lowest priority) is met exactly when it is the only task in its leg.
TEST(KinWbc, SwingFootTaskMetWhenFeasible) {
  std::mt19937 rng(9);
  Fixture f;
  WbcCommand cmd;
  Prepare(rng, {true, false, true, true}, &f, &cmd);
  TaskPriorityResult r;
  SolveTaskPriority(f.stack, f.A_inv, 1e-10, f.ws, &r);
  const Task& swing = f.stack.tasks[2];
  EXPECT_LT((swing.J * r.qdot - swing.velocity_des).norm(), 1e-8);
  EXPECT_LT((swing.J * r.qddot + swing.jdot_v - swing.acceleration_cmd).norm(), 1e-7);
}

TEST(KinWbc, OrientationErrorIsTheBodyFrameRotationVector) {
  const Eigen::Quaterniond q_cur(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d rot(0.2, -0.4, 0.5);
  const Eigen::Quaterniond q_des = q_cur * Eigen::Quaterniond(Eigen::AngleAxisd(rot.norm(), rot.normalized()));
  EXPECT_LT((OrientationErrorBody(q_cur, q_des) - rot).norm(), 1e-12);
  // The same rotation with the other sign of the quaternion gives the same (shortest) error.
  Eigen::Quaterniond flipped = q_des;
  flipped.coeffs() = -flipped.coeffs();
  EXPECT_LT((OrientationErrorBody(q_cur, flipped) - rot).norm(), 1e-12);
}

}  // namespace
}  // namespace tvmpc::wbc
