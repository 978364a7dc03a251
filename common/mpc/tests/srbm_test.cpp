// Numerical checks of the SRBM (eq. 11), its analytic Jacobian (eq. 20), the linearization order
// (eq. 12) and the exact ZOH discretization (eq. 23).
#include "common/mpc/srbm.hpp"
#include "common/mpc/srbm_integrator.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "common/mpc/tests/test_support.hpp"

namespace tvmpc::mpc {
namespace {


Eigen::Quaterniond Rpy(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

// 100 states: special orientations (roll ±90°, pitch ±90°, upside down) then seeded random ones.
std::vector<State> SampleStates(const SrbmParams& params) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Quaterniond> orientations = {
      Rpy(M_PI / 2, 0, 0),      Rpy(-M_PI / 2, 0, 0),
      Rpy(0, M_PI / 2, 0),      Rpy(0, -M_PI / 2, 0),
      Rpy(M_PI, 0, 0),          Rpy(0, 0, M_PI),
      Rpy(M_PI / 2, 0.3, -1.0), Eigen::Quaterniond::Identity()};
  while (orientations.size() < 100) {
    orientations.push_back(
        Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng))).normalized());
  }
  std::vector<State> states;
  for (const auto& q : orientations) {
    const Eigen::Vector3d r(u(rng), u(rng), 0.3 + 0.2 * u(rng));
    const Eigen::Vector3d v = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Vector3d w = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    states.push_back(MakeState(params, r, v, q, w));
  }
  return states;
}

TEST(Srbm, QuaternionRateJacobianMatchesCentralDifferences) {
  const SrbmParams params;
  double worst = 0;
  for (const State& x : SampleStates(params)) {
    Eigen::Vector4d F;
    Matrix4x13 J;
    QuaternionRateJacobian(params, x, &F, &J);
    ASSERT_LT((F - QuaternionRate(params, x)).norm(), 1e-12);
    Matrix4x13 J_fd;
    for (int i = 0; i < kStateSize; ++i) {
      const double h = 1e-6 * std::max(1.0, std::abs(x(i)));
      State xp = x;
      State xm = x;
      xp(i) += h;
      xm(i) -= h;
      J_fd.col(i) = (QuaternionRate(params, xp) - QuaternionRate(params, xm)) / (2 * h);
    }
    const double relative = (J - J_fd).norm() / std::max(1.0, J.norm());
    worst = std::max(worst, relative);
    EXPECT_LT(relative, 1e-6) << "state " << x.transpose();
  }
  std::printf("Jacobian: worst relative error vs central differences %.2e\n", worst);
  RecordProperty("worst_relative_jacobian_error", std::to_string(worst));
}

TEST(Srbm, LinearizationErrorIsSecondOrder) {
  const SrbmParams params;
  std::mt19937 rng(99);
  std::normal_distribution<double> n(0.0, 1.0);
  int checked = 0;
  for (const State& x : SampleStates(params)) {
    State d;
    for (int i = 0; i < kStateSize; ++i) d(i) = n(rng);
    Eigen::Vector4d F;
    Matrix4x13 J;
    QuaternionRateJacobian(params, x, &F, &J);
    auto error = [&](double eps) {
      return (QuaternionRate(params, x + eps * d) - F - J * (eps * d)).norm();
    };
    const double e1 = error(1e-3);
    const double e2 = error(0.5e-3);
    if (e1 < 1e-10) continue;  // locally linear direction: nothing to measure
    EXPECT_NEAR(e1 / e2, 4.0, 0.4);
    ++checked;
  }
  EXPECT_GT(checked, 90);
}

TEST(Srbm, LinearModelIsExactAtTheReference) {
  const SrbmParams params;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const State& x : SampleStates(params)) {
    FootPositions feet;
    for (auto& p : feet) p = Eigen::Vector3d(u(rng), u(rng), 0.1 * u(rng));
    const ContactFlags contact = {true, false, true, true};
    Input f;
    for (int i = 0; i < kInputSize; ++i) f(i) = 50 * u(rng);
    ContinuousModel model;
    LinearizeSrbm(params, x, feet, contact, &model);
    const State lin = model.A * x + model.B * f + model.c;
    EXPECT_LT((lin - SrbmDynamics(params, x, f, feet, contact)).norm(), 1e-9);
  }
}

TEST(Srbm, QuaternionKinematicsMatchClosedFormRotation) {
  // Constant world-frame ω: q(t) = exp(ω t) ⊗ q0, i.e. AngleAxis(|ω| t, ω/|ω|) * q0.
  const Eigen::Vector3d omega(1.3, -2.0, 4.5);
  const Eigen::Quaterniond q0 = Rpy(0.4, -1.2, 2.0);
  Eigen::Vector4d q = QuatToVector(q0);
  const double T = 2.0;
  const int steps = 2000;
  const double h = T / steps;
  auto rate = [&](const Eigen::Vector4d& qq) {
    return Eigen::Vector4d(QuaternionRateMatrix(qq) * omega);
  };
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector4d k1 = rate(q);
    const Eigen::Vector4d k2 = rate(q + 0.5 * h * k1);
    const Eigen::Vector4d k3 = rate(q + 0.5 * h * k2);
    const Eigen::Vector4d k4 = rate(q + h * k3);
    q += (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::Quaterniond exact = Eigen::AngleAxisd(omega.norm() * T, omega.normalized()) * q0;
  EXPECT_LT((q - QuatToVector(exact)).norm(), 1e-9);
  EXPECT_NEAR(q.norm(), 1.0, 1e-9);
  // The rotation matrix convention agrees with Eigen's.
  EXPECT_LT((RotationFromQuat(QuatToVector(exact)) - exact.toRotationMatrix()).norm(), 1e-12);
}

TEST(Srbm, ZohMatchesFineIntegrationOfTheLinearModel) {
  const SrbmParams params;
  const State x =
      MakeState(params, Eigen::Vector3d(0.3, -0.2, 0.29), Eigen::Vector3d(1.5, 0.2, -0.1),
                Rpy(0.3, -0.4, 1.0), Eigen::Vector3d(1.0, -3.0, 6.0));
  const FootPositions feet = {Eigen::Vector3d(0.5, -0.3, 0), Eigen::Vector3d(0.5, -0.1, 0),
                              Eigen::Vector3d(0.1, -0.3, 0), Eigen::Vector3d(0.1, -0.1, 0)};
  const ContactFlags contact = {true, true, false, true};
  Input u;
  u << 10, -5, 30, 0, 3, 25, 0, 0, 0, -4, 2, 35;
  ContinuousModel model;
  LinearizeSrbm(params, x, feet, contact, &model);
  for (double dt : {0.026, 0.1}) {
    DiscreteModel d;
    DiscretizeZoh(model, dt, &d);
    State y = x;
    const int steps = 4000;
    const double h = dt / steps;
    auto rate = [&](const State& s) { return State(model.A * s + model.B * u + model.c); };
    for (int i = 0; i < steps; ++i) y = Rk4Step(rate, y, h);
    const State zoh = d.Ad * x + d.Bd * u + d.cd;
    EXPECT_LT((zoh - y).norm(), 1e-10 * std::max(1.0, y.norm())) << "dt " << dt;
  }
}

TEST(Srbm, StructuredZohEqualsGenericZoh) {
  const SrbmParams params;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int structured = 0;
  for (const State& x : SampleStates(params)) {
    FootPositions feet;
    for (auto& p : feet) p = Eigen::Vector3d(u(rng), u(rng), 0.1 * u(rng));
    ContinuousModel model;
    LinearizeSrbm(params, x, feet, {true, true, false, true}, &model);
    for (double dt : {0.01, 0.026, 0.05}) {
      DiscreteModel a;
      DiscreteModel b;
      DiscretizeZoh(model, dt, &a);
      DiscretizeSrbmZoh(model, dt, &b);
      const double scale = std::max(1.0, a.Ad.norm());
      EXPECT_LT((a.Ad - b.Ad).norm(), 1e-10 * scale);
      EXPECT_LT((a.Bd - b.Bd).norm(), 1e-10 * std::max(1.0, a.Bd.norm()));
      EXPECT_LT((a.cd - b.cd).norm(), 1e-10 * std::max(1.0, a.cd.norm()));
      if ((model.A.block<4, 4>(kQuat, kQuat) * dt).cwiseAbs().rowwise().sum().maxCoeff() <= 0.5)
        ++structured;
    }
  }
  EXPECT_GT(structured, 200);  // most samples exercise the structured path, not the fallback
}

TEST(Srbm, DiscretePredictionConvergesToNonlinearIntegration) {
  // One step of the discrete model linearized at the initial state vs small-step RK4 of eq. (11):
  // r, ṙ, L2 are exact (the model is linear there); the quaternion error is second order in the
  // drift and shrinks with dt.
  const SrbmParams params;
  const State x = MakeState(params, Eigen::Vector3d(0.1, 0.0, 0.3), Eigen::Vector3d(1.0, 0.3, 0.0),
                            Rpy(0.2, -0.3, 0.5), Eigen::Vector3d(2.0, -1.0, 3.0));
  const FootPositions feet = {Eigen::Vector3d(0.3, -0.11, 0), Eigen::Vector3d(0.3, 0.11, 0),
                              Eigen::Vector3d(-0.1, -0.11, 0), Eigen::Vector3d(-0.1, 0.11, 0)};
  const ContactFlags contact = {true, true, true, true};
  Input u;
  u << 5, 0, 25, -3, 2, 20, 1, 1, 22, 0, -2, 24;
  ContinuousModel model;
  LinearizeSrbm(params, x, feet, contact, &model);
  std::vector<double> errors;
  for (double dt : {0.026, 0.013, 0.0065}) {
    DiscreteModel d;
    DiscretizeZoh(model, dt, &d);
    const State pred = d.Ad * x + d.Bd * u + d.cd;
    const State truth = IntegrateSrbm(params, x, u, feet, contact, dt, 2000);
    EXPECT_LT((pred.head<9>() - truth.head<9>()).norm(), 1e-9) << "dt " << dt;
    errors.push_back((pred.tail<4>() - truth.tail<4>()).norm());
  }
  EXPECT_LT(errors[0], 2e-3);
  EXPECT_GT(errors[0] / errors[1], 3.0);
  EXPECT_GT(errors[1] / errors[2], 3.0);
  std::printf("one-step quaternion error: %.2e %.2e %.2e (dt 0.026, 0.013, 0.0065)\n", errors[0],
              errors[1], errors[2]);
  RecordProperty("quat_error_dt_0_026", std::to_string(errors[0]));
}

}  // namespace
}  // namespace tvmpc::mpc
