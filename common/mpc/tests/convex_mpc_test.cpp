// Convex-MPC baseline (common/mpc/convex_mpc): state conversions, QP optimality (independent KKT check), zero
// swing forces, the world-z friction pyramid, yaw unwrapping, input rejection, no allocation after warm-up, and
// offline standing balance on the nonlinear SRBM.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "common/mpc/convex_mpc.hpp"
#include "common/mpc/heuristics.hpp"
#include "common/mpc/srbm_integrator.hpp"
#include "common/mpc/tests/test_support.hpp"
#include "common/qp/kkt.hpp"
#include "common/service/allocation_counter.hpp"

namespace tvmpc::mpc {
namespace {

constexpr double kDt = 0.026;
constexpr int kHorizon = 10;
const Eigen::Vector3d kFeet[kNumLegs] = {{0.19, -0.11, 0.0}, {0.19, 0.11, 0.0}, {-0.19, -0.11, 0.0},
                                         {-0.19, 0.11, 0.0}};

// Schedule with feet at kFeet (shifted by `offset`); `trot` alternates diagonal pairs every 5 steps starting with
// FR/HL in stance for `first_stance_steps` steps.
HorizonSchedule MakeSchedule(bool trot, int first_stance_steps = 5, const Eigen::Vector3d& offset = {0, 0, 0}) {
  HorizonSchedule s;
  s.horizon = kHorizon;
  s.dt_s = kDt;
  for (int k = 0; k < kHorizon; ++k) {
    const bool pair_a = ((k + 5 - first_stance_steps) / 5) % 2 == 0;  // FR/HL in stance
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const bool a_leg = leg == 0 || leg == 3;
      s.in_contact[k][leg] = !trot || (a_leg == pair_a);
      s.foot_position_world[k][leg] = kFeet[leg] + offset;
      s.plane_rotation[k][leg].setIdentity();
      s.mu[k][leg] = 0.4;
      s.fz_max_n[k][leg] = 120;
    }
  }
  return s;
}

PlannerInput StandInput(const MeasuredState& measured, const Eigen::Vector3d& target, double target_yaw = 0,
                        bool trot = false) {
  PlannerInput in;
  in.measured = measured;
  in.schedule = MakeSchedule(trot);
  HoldPoseHeuristic(target, Eigen::Quaterniond(Eigen::AngleAxisd(target_yaw, Eigen::Vector3d::UnitZ())), kHorizon,
                    &in.heuristic);
  return in;
}

MeasuredState Perturbed() {
  MeasuredState m;
  m.position_world = Eigen::Vector3d(0.02, -0.01, 0.26);
  m.velocity_world = Eigen::Vector3d(0.1, 0.05, -0.1);
  m.orientation = QuaternionFromEulerZyx(Eigen::Vector3d(0.08, -0.05, 0.1));
  m.omega_world = Eigen::Vector3d(0.2, -0.1, 0.3);
  return m;
}

TEST(ConvexMpcConversion, RoundTripThroughTwelveStates) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const SrbmParams body;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d rpy(0.6 * u(rng), 0.6 * u(rng), 3.0 * u(rng));
    const Eigen::Vector3d r(u(rng), u(rng), 0.3 + 0.1 * u(rng)), v(u(rng), u(rng), u(rng)), w(u(rng), u(rng), u(rng));
    const State x = MakeState(body, r, v, QuaternionFromEulerZyx(rpy), w);
    const ConvexState c = ToConvexState(body, x);
    EXPECT_NEAR((c.segment<3>(0) - rpy).norm(), 0, 1e-12);
    EXPECT_NEAR((c.segment<3>(6) - w).norm(), 0, 1e-10) << "ω recovered from L2 with the lumped inertia";
    const State back = FromConvexState(body, c);
    EXPECT_NEAR((back.head<9>() - x.head<9>()).norm(), 0, 1e-10);
    EXPECT_NEAR(std::abs(back.segment<4>(kQuat).dot(x.segment<4>(kQuat))), 1.0, 1e-12);
  }
}

TEST(ConvexMpc, QpSolutionSatisfiesKktAndForceConstraints) {
  ConvexMpc mpc{ConvexMpcConfig{}};
  for (bool trot : {false, true}) {
    PlannerInput in = StandInput(Perturbed(), Eigen::Vector3d(0, 0, 0.29), 0.0, trot);
    in.schedule = MakeSchedule(trot, 3);
    PlannerOutput out;
    ASSERT_EQ(mpc.Update(in, &out), PlannerStatus::kOk);
    ASSERT_NE(mpc.last_problem(), nullptr);
    const qp::Result& r = mpc.last_result();
    const int n = mpc.last_problem()->num_variables();
    const int m = mpc.last_problem()->num_constraints();
    EXPECT_EQ(n, 3 * (trot ? 2 * kHorizon : 4 * kHorizon)) << "swing feet have no variables";
    const qp::KktResiduals kkt = qp::ComputeKktResiduals(*mpc.last_problem(), r.x.head(n), r.y.head(m), r.z.head(n));
    EXPECT_TRUE(qp::SatisfiesKkt(kkt, 1e-6)) << kkt.primal << " " << kkt.dual << " " << kkt.complementarity;
    double total_fz = 0;
    for (int k = 0; k < kHorizon; ++k) {
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Eigen::Vector3d f = out.forces[k].segment<3>(3 * leg);
        if (!in.schedule.in_contact[k][leg]) {
          EXPECT_EQ(f, Eigen::Vector3d::Zero()) << "swing foot " << leg << " step " << k;
          continue;
        }
        EXPECT_LE(std::abs(f.x()), 0.4 * f.z() + 1e-6);
        EXPECT_LE(std::abs(f.y()), 0.4 * f.z() + 1e-6);
        EXPECT_GE(f.z(), -1e-6);
        EXPECT_LE(f.z(), 120 + 1e-6);
        if (k == 0) total_fz += f.z();
      }
    }
    // The body is low and falling: the first step pushes up with more than its weight.
    EXPECT_GT(total_fz, 9.0 * 9.81) << (trot ? "trot" : "stand");
    EXPECT_TRUE(out.predicted[kHorizon].allFinite());
  }
}

TEST(ConvexMpc, PredictionMatchesNonlinearModelOverOneStep) {
  ConvexMpc mpc{ConvexMpcConfig{}};
  MeasuredState m = Perturbed();
  // Level body (yaw only): where the yaw-only model is exact apart from the rotation during the step.
  m.orientation = QuaternionFromEulerZyx(Eigen::Vector3d(0, 0, 0.1));
  m.omega_world = Eigen::Vector3d(0.05, -0.03, 0.1);
  PlannerInput in = StandInput(m, Eigen::Vector3d(0, 0, 0.29));
  PlannerOutput out;
  ASSERT_EQ(mpc.Update(in, &out), PlannerStatus::kOk);
  FootPositions feet;
  ContactFlags contact;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    feet[leg] = kFeet[leg];
    contact[leg] = true;
  }
  const State next = IntegrateSrbm(SrbmParams{}, out.predicted[0], out.forces[0], feet, contact, kDt, 20);
  // Small-angle model: position and velocity to millimetres / centimetres per second over one step.
  EXPECT_NEAR((next.head<3>() - out.predicted[1].head<3>()).norm(), 0, 1e-3);
  EXPECT_NEAR((next.segment<3>(3) - out.predicted[1].segment<3>(3)).norm(), 0, 2e-2);
  // Orientation: the yaw-only, small-angle model against the exact rotation, to a fraction of the step's rotation.
  const Eigen::Quaterniond q_true = VectorToQuat(next.segment<4>(kQuat));
  const Eigen::Quaterniond q_pred = VectorToQuat(out.predicted[1].segment<4>(kQuat));
  const double step_rotation = q_true.angularDistance(m.orientation);
  EXPECT_GT(step_rotation, 5e-3);
  EXPECT_LT(q_true.angularDistance(q_pred), 0.1 * step_rotation);
}

TEST(ConvexMpc, YawReferenceIsUnwrappedFromTheMeasuredYaw) {
  ConvexMpc mpc{ConvexMpcConfig{}};
  MeasuredState m;
  m.position_world = Eigen::Vector3d(0, 0, 0.29);
  m.orientation = QuaternionFromEulerZyx(Eigen::Vector3d(0, 0, 3.1));
  PlannerOutput wrapped, direct;
  // Target yaw 3.1 + 0.1 rad, given once as −π-wrapped (−3.083) and once unwrapped (3.2).
  ASSERT_EQ(mpc.Update(StandInput(m, m.position_world, 3.2 - 2 * EIGEN_PI), &wrapped), PlannerStatus::kOk);
  ASSERT_EQ(mpc.Update(StandInput(m, m.position_world, 3.2), &direct), PlannerStatus::kOk);
  for (int k = 0; k < kHorizon; ++k) EXPECT_NEAR((wrapped.forces[k] - direct.forces[k]).norm(), 0, 1e-6);
  // And the correction is small: a 0.1 rad yaw error needs only modest tangential forces.
  double max_tangential = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    max_tangential = std::max(max_tangential, direct.forces[0].segment<2>(3 * leg).norm());
  }
  EXPECT_LT(max_tangential, 15.0);
  EXPECT_GT(max_tangential, 0.1);
}

TEST(ConvexMpc, RejectsInvalidInput) {
  ConvexMpc mpc{ConvexMpcConfig{}};
  PlannerInput in = StandInput(Perturbed(), Eigen::Vector3d(0, 0, 0.29));
  PlannerOutput out;
  in.schedule.horizon = kHorizon - 1;
  EXPECT_EQ(mpc.Update(in, &out), PlannerStatus::kInvalidInput);
  in.schedule.horizon = kHorizon;
  in.heuristic[4](2) = std::nan("");
  EXPECT_EQ(mpc.Update(in, &out), PlannerStatus::kInvalidInput);
  EXPECT_EQ(out.status, PlannerStatus::kInvalidInput);
  in = StandInput(Perturbed(), Eigen::Vector3d(0, 0, 0.29));
  in.schedule.mu[2][1] = 0.0;
  EXPECT_EQ(mpc.Update(in, &out), PlannerStatus::kInvalidInput);
  ConvexMpcConfig bad;
  bad.horizon = 1;
  EXPECT_THROW(ConvexMpc{bad}, std::invalid_argument);
  bad = ConvexMpcConfig{};
  bad.force_weight = 0;
  EXPECT_THROW(ConvexMpc{bad}, std::invalid_argument);
}

TEST(ConvexMpc, FlightHorizonNeedsNoQp) {
  ConvexMpc mpc{ConvexMpcConfig{}};
  PlannerInput in = StandInput(Perturbed(), Eigen::Vector3d(0, 0, 0.29));
  for (int k = 0; k < kHorizon; ++k) in.schedule.in_contact[k] = {false, false, false, false};
  PlannerOutput out;
  ASSERT_EQ(mpc.Update(in, &out), PlannerStatus::kOk);
  // Ballistic prediction: z(t) = z0 + vz t − ½ g t².
  const double t = kHorizon * kDt;
  EXPECT_NEAR(out.predicted[kHorizon](2), 0.26 - 0.1 * t - 0.5 * 9.81 * t * t, 1e-9);
}

TEST(ConvexMpc, NoAllocationAfterWarmUp) {
  ConvexMpc mpc{ConvexMpcConfig{}};
  PlannerInput stand = StandInput(Perturbed(), Eigen::Vector3d(0, 0, 0.29));
  PlannerInput trot = StandInput(Perturbed(), Eigen::Vector3d(0, 0, 0.29), 0.0, true);
  PlannerOutput out;
  ASSERT_EQ(mpc.Update(stand, &out), PlannerStatus::kOk);
  ASSERT_EQ(mpc.Update(trot, &out), PlannerStatus::kOk);
  const int64_t before = ::tvmpc::testing::AllocationCount();
  for (int i = 0; i < 5; ++i) {
    trot.measured.position_world.z() = 0.27 + 0.005 * i;
    ASSERT_EQ(mpc.Update(trot, &out), PlannerStatus::kOk);
    ASSERT_EQ(mpc.Update(stand, &out), PlannerStatus::kOk);
  }
  EXPECT_EQ(::tvmpc::testing::AllocationCount() - before, 0);
}

// Closed loop on the nonlinear SRBM: forces of the first step held for each 26 ms period (RK4, 8 substeps).
// With fixed feet the x/y weights are raised from MIT's 2 to 20: with MIT's weights moving the CoM sideways costs
// more force penalty (cancelling the roll torque of f_y) than the position error, and the body drifts off sideways
// after ~1.5 s (measured here); in locomotion MIT relies on the footstep heuristic for that feedback instead.
// The force penalty also leaves a steady height offset of about +5 mm (measured 0.2951 m for 0.29 m).
TEST(ConvexMpc, OfflineStandingBalanceRecoversFromAPerturbation) {
  ConvexMpcConfig cfg;
  cfg.state_weights(3) = cfg.state_weights(4) = 20.0;
  ConvexMpc mpc{cfg};
  const SrbmParams body;
  const MeasuredState m0 = Perturbed();
  State x = MakeState(body, m0.position_world, m0.velocity_world, m0.orientation, m0.omega_world);
  const Eigen::Vector3d target(0, 0, 0.29);
  FootPositions feet;
  ContactFlags contact;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    feet[leg] = kFeet[leg];
    contact[leg] = true;
  }
  PlannerOutput out;
  double max_tilt = 0;
  for (int step = 0; step < 80; ++step) {  // 2.08 s
    const MeasuredState m = MeasureSrbm(body, x);
    ASSERT_EQ(mpc.Update(StandInput(m, target), &out), PlannerStatus::kOk) << "step " << step;
    x = IntegrateSrbm(body, x, out.forces[0], feet, contact, kDt, 8);
    const Eigen::Vector3d rpy = EulerZyxFromQuaternion(VectorToQuat(x.segment<4>(kQuat)));
    if (step > 40) max_tilt = std::max({max_tilt, std::abs(rpy.x()), std::abs(rpy.y())});
  }
  const Eigen::Vector3d rpy = EulerZyxFromQuaternion(VectorToQuat(x.segment<4>(kQuat)));
  EXPECT_NEAR(x(2), 0.29, 8e-3);
  EXPECT_LT(x.segment<2>(0).norm(), 5e-3);
  EXPECT_LT(x.segment<3>(kVel).norm(), 5e-3);
  EXPECT_LT(std::abs(rpy.x()) + std::abs(rpy.y()), 2e-3);
  EXPECT_LT(std::abs(rpy.z()), 5e-3);
  EXPECT_LT(max_tilt, 0.01);
}


ConvexMpcConfig WithoutReferenceFeedback() {
  ConvexMpcConfig c;
  c.max_position_error_m = 0;
  c.max_yaw_error_rad = 0;
  c.tilt_integral_gain_per_s = 0;
  return c;
}

// Reference feedback state: the world desired position advances with the reference velocity while the body stays
// put, until clamped at max_position_error_m; the desired yaw likewise with the reference yaw rate; the tilt
// integral grows with a constant pitch error until clamped; `restart` resets all three.
TEST(ConvexMpcReference, FeedbackStateIntegratesClampsAndResets) {
  ConvexMpcConfig cfg;  // defaults: 0.1 m, 0.2 rad, 1/s, 0.25 rad
  ConvexMpc mpc{cfg};
  MeasuredState m;
  m.position_world = Eigen::Vector3d(0.3, -0.2, 0.29);
  m.orientation = QuaternionFromEulerZyx(Eigen::Vector3d(0, 0.1, 0.4));  // pitched 0.1 rad nose-down
  LocomotionCommand cmd;
  cmd.velocity_world = Eigen::Vector3d(0.5, 0, 0);
  cmd.yaw_rate_rad_s = 0.5;
  PlannerInput in;
  in.schedule = MakeSchedule(true, 5, Eigen::Vector3d(0.3, -0.2, 0));
  in.measured = m;
  WalkingHeuristic(SrbmParams{}, m, cmd, TerrainPlane(), BodyAlignment::kLevel, kHorizon, kDt, &in.heuristic);
  PlannerOutput out;
  ASSERT_EQ(mpc.Update(in, &out), PlannerStatus::kOk);
  EXPECT_NEAR(mpc.position_offset().norm(), 0, 1e-12) << "first update starts at the heuristic";
  EXPECT_NEAR(mpc.yaw_offset(), 0, 1e-12);
  EXPECT_NEAR(mpc.tilt_compensation().norm(), 0, 1e-12);
  for (int i = 1; i <= 3; ++i) {
    ASSERT_EQ(mpc.Update(in, &out), PlannerStatus::kOk);
    EXPECT_NEAR(mpc.position_offset().x(), 0.5 * kDt * i, 1e-9);
    EXPECT_NEAR(mpc.position_offset().y(), 0, 1e-9);
    EXPECT_NEAR(mpc.yaw_offset(), 0.5 * kDt * i, 1e-9);
    EXPECT_NEAR(mpc.tilt_compensation().y(), -0.1 * kDt * i, 1e-9) << "pitch error 0 − 0.1 integrated";
    EXPECT_NEAR(mpc.tilt_compensation().x(), 0, 1e-9);
  }
  for (int i = 0; i < 200; ++i) ASSERT_EQ(mpc.Update(in, &out), PlannerStatus::kOk);
  EXPECT_NEAR(mpc.position_offset().norm(), 0.1, 1e-9);
  EXPECT_NEAR(mpc.yaw_offset(), 0.2, 1e-9);
  EXPECT_NEAR(mpc.tilt_compensation().y(), -0.25, 1e-9);
  in.restart = true;
  ASSERT_EQ(mpc.Update(in, &out), PlannerStatus::kOk);
  EXPECT_NEAR(mpc.position_offset().norm() + std::abs(mpc.yaw_offset()) + mpc.tilt_compensation().norm(), 0, 1e-12);
  // Disabled: nothing accumulates.
  ConvexMpc plain{WithoutReferenceFeedback()};
  in.restart = false;
  for (int i = 0; i < 5; ++i) ASSERT_EQ(plain.Update(in, &out), PlannerStatus::kOk);
  EXPECT_EQ(plain.position_offset().norm() + std::abs(plain.yaw_offset()) + plain.tilt_compensation().norm(), 0.0);
}

// Offline trot (nonlinear SRBM, RK4) at 0.5 m/s with an unmodelled disturbance like the one measured in Simbody
// (feet touching down outside the planned stance: about −4 N along x per stance foot, a nose-down torque, plus a
// small yaw torque): with MIT's weights alone the baseline leans and runs off speed and heading; with the
// reference feedback it holds speed, pitch and heading. Figures printed.
struct DisturbedTrot {
  double mean_vx = 0;       // last 2 s
  double mean_pitch = 0;    // last 2 s
  double final_yaw = 0;
  double lateral_m = 0;     // final y
};

DisturbedTrot RunDisturbedTrot(const ConvexMpcConfig& cfg) {
  const SrbmParams body;
  ConvexMpc mpc{cfg};
  testing::TestGaitSpec spec;
  spec.pattern = testing::TestPattern::kTrot;
  testing::TestGait gait(spec);
  testing::FootholdCommand foothold;
  foothold.velocity_world = Eigen::Vector3d(0.5, 0, 0);
  State x = MakeState(body, Eigen::Vector3d(0, 0, 0.29), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                      Eigen::Vector3d::Zero());
  PlannerInput in;
  PlannerOutput out;
  DisturbedTrot r;
  const int steps = 200;  // 5.2 s
  int averaged = 0;
  for (int step = 0; step < steps; ++step) {
    in.restart = step == 0;
    in.measured = MeasureSrbm(body, x);
    LocomotionCommand cmd;
    const double yaw = HeadingYaw(in.measured.orientation);
    cmd.velocity_world = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0.5, 0, 0);
    foothold.velocity_world = cmd.velocity_world;
    gait.Fill(step * kDt, x, foothold, kHorizon, kDt, &in.schedule);
    WalkingHeuristic(body, in.measured, cmd, TerrainPlane(), BodyAlignment::kLevel, kHorizon, kDt, &in.heuristic);
    Input u = Input::Zero();
    if (mpc.Update(in, &out) == PlannerStatus::kOk) u = out.forces[0];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!in.schedule.in_contact[0][leg]) continue;
      const bool right = leg == 0 || leg == 2;
      u(3 * leg) += -4.0 + (right ? -1.0 : 1.0);
    }
    x = IntegrateSrbm(body, x, u, in.schedule.foot_position_world[0], in.schedule.in_contact[0], kDt, 8);
    x.segment<4>(kQuat).normalize();
    if (step >= steps - 77) {
      r.mean_vx += x(kVel);
      r.mean_pitch += EulerZyxFromQuaternion(VectorToQuat(x.segment<4>(kQuat))).y();
      ++averaged;
    }
  }
  r.mean_vx /= averaged;
  r.mean_pitch /= averaged;
  r.final_yaw = EulerZyxFromQuaternion(VectorToQuat(x.segment<4>(kQuat))).z();
  r.lateral_m = x(1);
  return r;
}

TEST(ConvexMpcReference, ReferenceFeedbackRejectsAnUnmodelledTorqueInATrot) {
  const DisturbedTrot a = RunDisturbedTrot(WithoutReferenceFeedback());
  const DisturbedTrot b = RunDisturbedTrot(ConvexMpcConfig{});
  std::printf("disturbed trot 0.5 m/s, MIT weights: without / with reference feedback: vx %.3f / %.3f m/s, pitch "
              "%.4f / %.4f rad, yaw %.4f / %.4f rad, lateral %.3f / %.3f m\n",
              a.mean_vx, b.mean_vx, a.mean_pitch, b.mean_pitch, a.final_yaw, b.final_yaw, a.lateral_m, b.lateral_m);
  EXPECT_NEAR(b.mean_vx, 0.5, 0.025);
  EXPECT_LT(std::abs(b.mean_pitch), 0.02);
  EXPECT_LT(std::abs(b.final_yaw), 0.05);
  EXPECT_LT(std::abs(b.lateral_m), 0.05);
  // The disturbance matters without the feedback (so the figures above show what the feedback does).
  EXPECT_GT(std::abs(a.mean_pitch), 3 * std::abs(b.mean_pitch) + 0.01);
}

}  // namespace
}  // namespace tvmpc::mpc
