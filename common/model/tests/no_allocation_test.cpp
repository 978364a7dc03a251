// The real-time entry points do not allocate: a counting global operator new in this test
// binary must not move while they run (after one warm-up call).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "common/model/dynamics.hpp"
#include "common/model/leg_kinematics.hpp"
#include "common/model/tests/model_test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC 12 flags free() on memory from the (replaced) operator new once it inlines across
// call sites; the pairing is correct because the replacement above allocates with malloc.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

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

  const long before = g_allocations.load();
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
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace tvmpc::model::test
