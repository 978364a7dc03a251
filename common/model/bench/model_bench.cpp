// model_bench: median wall time per call of the model algorithms on the Mini Cheetah URDF, and
// of the same quantities computed through Simbody (the rejected alternative, docs/model.md).
// Usage: model_bench [urdf_path]. Prints one line per figure; target: full set < 30 us.

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "common/model/dynamics.hpp"
#include "common/model/leg_kinematics.hpp"
#include "common/model/tests/model_test_support.hpp"
#include "common/model/tests/simbody_reference.hpp"

namespace tvmpc::model {
namespace {

// This thread's CPU time [us]: robust against the other processes sharing the cores.
double ThreadCpuMicroseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

// Median over `batches` of the mean thread-CPU time of `calls` calls [us].
template <typename F>
double MedianMicroseconds(F&& f, int calls, int batches = 31) {
  std::vector<double> per_call;
  for (int b = 0; b < batches; ++b) {
    const double start = ThreadCpuMicroseconds();
    for (int i = 0; i < calls; ++i) f(i);
    per_call.push_back((ThreadCpuMicroseconds() - start) / calls);
  }
  std::nth_element(per_call.begin(), per_call.begin() + batches / 2, per_call.end());
  return per_call[batches / 2];
}

int Run(const std::string& urdf) {
  const RobotModel model = LoadRobotModel(urdf);
  RobotData data(model);
  test::RandomState rs(7);
  constexpr int kStates = 64;
  std::vector<ConfigVector> q(kStates);
  std::vector<VelocityVector> v(kStates);
  for (int i = 0; i < kStates; ++i) {
    q[i] = rs.Config();
    v[i] = rs.Velocity();
  }
  double sink = 0.0;
  const auto report = [](const char* what, double us) {
    std::printf("%-58s %9.3f us\n", what, us);
  };

  std::printf("model_bench: %s (thread CPU time per call, median of 31 batches)\n", urdf.c_str());
  report("full dynamics set: ComputeDynamics (M, h, g, 4 J, Jdot v, CoM)",
         MedianMicroseconds(
             [&](int i) {
               ComputeDynamics(model, data, q[i % kStates], v[i % kStates]);
               sink += data.M(7, 7) + data.Jdot_v_W_foot[0].x();
             },
             2000));
  report("mass matrix: ComputeMassMatrix (CRBA)", MedianMicroseconds(
                                                      [&](int i) {
                                                        ComputeMassMatrix(model, data,
                                                                          q[i % kStates]);
                                                        sink += data.M(7, 7);
                                                      },
                                                      2000));
  report("bias + gravity: ComputeBias (RNEA)", MedianMicroseconds(
                                                   [&](int i) {
                                                     ComputeBias(model, data, q[i % kStates],
                                                                 v[i % kStates]);
                                                     sink += data.h(7);
                                                   },
                                                   2000));
  report("4 foot Jacobians + Jdot v: ComputeFootJacobians",
         MedianMicroseconds(
             [&](int i) {
               ComputeFootJacobians(model, data, q[i % kStates], v[i % kStates]);
               sink += data.J_W_foot[1](2, 7);
             },
             2000));
  report("leg FK + Jacobian, closed form, one leg",
         MedianMicroseconds(
             [&](int i) {
               Eigen::Vector3d p;
               Eigen::Matrix3d J;
               ClosedFormFootJacobianHip(model.legs[i % 4].geometry,
                                         q[i % kStates].segment<3>(kQJoints), &p, &J);
               sink += p.z() + J(1, 1);
             },
             20000));
  report("leg FK + Jacobian, general chain (body frame), one leg",
         MedianMicroseconds(
             [&](int i) {
               Eigen::Vector3d p;
               Eigen::Matrix3d J;
               LegKinematicsBody(model, i % 4, q[i % kStates].segment<3>(kQJoints), &p, &J);
               sink += p.z() + J(1, 1);
             },
             20000));
  report("leg IK, closed form, one leg",
         MedianMicroseconds(
             [&](int i) {
               Eigen::Vector3d q_leg;
               ClosedFormLegIk(model.legs[i % 4].geometry,
                               Eigen::Vector3d(0.01 * (i % 7), 0.07, -0.28), &q_leg);
               sink += q_leg(2);
             },
             20000));

  test::SimbodyQuadruped simbody(model);
  report("Simbody reference: set state + realize + calcM + residual",
         MedianMicroseconds(
             [&](int i) {
               simbody.Set(q[i % kStates], v[i % kStates]);
               sink += simbody.M()(7, 7) + simbody.Bias()(7);
             },
             200, 11));
  std::printf("(checksum %g)\n", sink);
  return 0;
}

}  // namespace
}  // namespace tvmpc::model

int main(int argc, char** argv) {
  const std::string urdf = argc > 1 ? argv[1] : tvmpc::model::test::UrdfPath();
  return tvmpc::model::Run(urdf);
}
