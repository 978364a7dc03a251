// The real-time entry points do not allocate: the counting global operator new linked into this
// test binary (common/service/allocation_counter.hpp) must not move while they run (after one
// warm-up call).

#include <gtest/gtest.h>

#include <cstdint>

#include "common/model/dynamics.hpp"
#include "common/model/leg_kinematics.hpp"
#include "common/model/tests/model_test_support.hpp"
#include "common/service/allocation_counter.hpp"

namespace tvmpc::model::test {
namespace {

TEST(NoAllocationTest, DynamicsAndKinematics) {
  const RobotModel model = LoadRobotModel(UrdfPath());
  RobotData data(model);
  RandomState rs(31);
  const ConfigVector q = rs.Config();
  const VelocityVector v = rs.Velocity();
  const VelocityVector a = rs.Velocity();
  const Eigen::VectorXd q_dynamic = q;  // callers with dynamic vectors must not allocate either
  const Eigen::VectorXd v_dynamic = v;
  ConfigVector q_next;
  Eigen::Vector3d p, q_leg;
  Eigen::Matrix3d J;
  ASSERT_EQ(ComputeDynamics(model, data, q, v), ModelStatus::kOk);  // warm-up

  const int64_t before = tvmpc::testing::AllocationCount();
  for (int i = 0; i < 10; ++i) {
    ComputeDynamics(model, data, q, v);
    ComputeDynamics(model, data, q_dynamic, v_dynamic);
    ComputeMassMatrix(model, data, q);
    ComputeBias(model, data, q, v);
    ComputeGravity(model, data, q);
    ComputeFootJacobians(model, data, q, v);
    InverseDynamics(model, data, q, v, a);
    ForwardKinematics(model, data, q, v);
    IntegrateConfiguration(q, v, 0.002, q_next);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      LegKinematicsBody(model, leg, Eigen::Vector3d(0, -0.8, 1.6), &p, &J);
      ClosedFormFootJacobianHip(model.legs[leg].geometry, Eigen::Vector3d(0, -0.8, 1.6), &p, &J);
      ClosedFormLegIk(model.legs[leg].geometry, p, &q_leg);
    }
  }
  EXPECT_EQ(tvmpc::testing::AllocationCount() - before, 0);
}

}  // namespace
}  // namespace tvmpc::model::test
