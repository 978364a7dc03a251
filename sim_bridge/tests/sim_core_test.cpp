// SimCore physics checks (in-process, no DDS): free fall, settling, energy, standing, slopes, valley,
// determinism, command handling, sensors. Tolerances are explicit; all randomness is seeded.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "sim_bridge/sim_core.hpp"
#include "sim_bridge/tests/sim_test_util.hpp"

namespace tvmpc::sim {
namespace {

using testing::HoldCommand;
using testing::TestConfig;

const Eigen::Vector3d kStandQ(0.0, -0.8, 1.6);
const Eigen::Vector3d kFoldedQ(0.0, -1.4, 2.7);

Terrain Slope(double pitch_rad, double friction) {
  Terrain t = FlatTerrain(friction);
  t.surfaces[0].R_WS = RotationFromRpy(Eigen::Vector3d(0.0, pitch_rad, 0.0));
  return t;
}

// The physics checks run for every integrator a user can pick as validated: the former CPodes default, the former
// fixed-step default (0.1 ms, contact damping explicit) and today's (0.2 ms, contact damping implicit)
// (docs/simulator.md, "Integrators"); the shipped config must be one of them.
struct IntegratorCase {
  const char* name;
  IntegratorMethod method;
  double fixed_step_s;
  double accuracy;
  bool implicit_damping;
};
const IntegratorCase kIntegratorCases[] = {
    {"cpodes_3e3", IntegratorMethod::kCpodes, 0.0, 3e-3, true},
    {"semi_explicit_euler_100us_explicit", IntegratorMethod::kSemiExplicitEuler, 1.0e-4, 3e-3, false},
    {"semi_explicit_euler_200us_implicit", IntegratorMethod::kSemiExplicitEuler, 2.0e-4, 3e-3, true},
};

SimConfig TestConfig(const IntegratorCase& ic) {
  SimConfig c = testing::TestConfig();
  c.integrator.method = ic.method;
  c.integrator.fixed_step_s = ic.fixed_step_s;
  c.integrator.accuracy = ic.accuracy;
  c.integrator.implicit_contact_damping = ic.implicit_damping;
  return c;
}

class Physics : public ::testing::TestWithParam<IntegratorCase> {};

std::string CaseName(const ::testing::TestParamInfo<IntegratorCase>& info) { return info.param.name; }

TEST(SimCore, ShippedConfigUsesAnIntegratorTheseChecksCover) {
  const SimConfig c = testing::TestConfig();
  bool covered = false;
  for (const IntegratorCase& ic : kIntegratorCases) {
    covered = covered || (c.integrator.method == ic.method && c.integrator.fixed_step_s == ic.fixed_step_s &&
                          (ic.fixed_step_s > 0.0 || c.integrator.accuracy == ic.accuracy) &&
                          (ic.fixed_step_s == 0.0 || c.integrator.implicit_contact_damping == ic.implicit_damping));
  }
  EXPECT_TRUE(covered) << "configs/sim_bridge.yaml picks an integrator setting the physics checks do not run";
}

void RunTicks(SimCore* sim, int ticks, const LowCmdInput* cmd = nullptr) {
  for (int k = 0; k < ticks; ++k) {
    if (cmd != nullptr) sim->SubmitCommand(*cmd);
    ASSERT_EQ(sim->Step(), StepStatus::kOk) << "tick " << sim->tick();
  }
}

TEST(SimCore, BuildsTheUrdfRobot) {
  SimCore sim(TestConfig(), FlatTerrain(0.8));
  EXPECT_NEAR(sim.total_mass_kg(), 8.912, 1e-3);  // URDF total (rotors lumped), docs/model.md
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  // Folded start: joints at the folded pose and the lowest sphere resting on z = 0.
  for (int j = 0; j < kNumJoints; ++j) EXPECT_NEAR(gt.q[j], kFoldedQ[j % 3], 1e-12);
  EXPECT_GT(gt.position_W.z(), 0.0);
  EXPECT_LT(gt.position_W.z(), 0.15);
  // Foot order FR, FL, HR, HL: front feet at +x, left feet at +y.
  EXPECT_GT(gt.foot_position_W[0].x(), gt.foot_position_W[2].x());
  EXPECT_LT(gt.foot_position_W[0].y(), 0.0);
  EXPECT_GT(gt.foot_position_W[1].y(), 0.0);
}

TEST_P(Physics, FreeFallMatchesHalfGTSquaredAndAccelerometerReadsZero) {
  SimConfig c = TestConfig(GetParam());
  c.integrator.accuracy = 1e-6;  // checks the physics, not the integrator's error control
  SimCore sim(c, Terrain{});     // no ground at all
  // A fixed-step first-order method lags the exact fall by g h t / 2 (semi-explicit Euler: velocity exact,
  // position from the end-of-step velocity); the error-controlled ones are held to 1e-5.
  Eigen::Matrix<double, kNumJoints, 1> q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = kStandQ[j % 3];
  ASSERT_TRUE(sim.ResetToPose(Eigen::Vector3d(0.0, 0.0, 10.0), Eigen::Quaterniond::Identity(), q));
  RunTicks(&sim, 250);  // 0.5 s
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  const double t = gt.sim_time_s;
  ASSERT_NEAR(t, 0.5, 1e-12);
  const double position_tol = c.integrator.fixed_step_s > 0.0 ? 0.5 * 9.81 * c.integrator.fixed_step_s * t + 1e-7 : 1e-5;
  EXPECT_NEAR(gt.position_W.z(), 10.0 - 0.5 * 9.81 * t * t, position_tol);
  EXPECT_NEAR(gt.velocity_W.z(), -9.81 * t, 1e-5);
  EXPECT_NEAR(gt.position_W.x(), 0.0, 1e-6);
  LowStateOutput ls;
  sim.Sense(&ls);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ls.accel_m_s2[i], 0.0, 1e-3) << i;
}

TEST_P(Physics, DroppedPassiveRobotComesToRestWithoutSinking) {
  SimConfig c = TestConfig(GetParam());
  c.initial.pose = InitialPose::kStanding;
  c.initial.clearance_m = 0.10;
  SimCore sim(c, FlatTerrain(0.8));
  RunTicks(&sim, 1500);  // 3 s, no command: damping mode
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  const Eigen::Vector3d p3 = gt.position_W;
  RunTicks(&sim, 500);
  sim.GetGroundTruth(&gt);
  // The trunk is at rest; the damped legs may still settle very slowly (abad ~0.15 rad/s, KE ~1e-4 J).
  EXPECT_LT(gt.kinetic_energy_j, 1e-3);
  EXPECT_LT(gt.velocity_W.norm(), 1e-3);
  EXPECT_LT(gt.omega_W.norm(), 1e-2);
  EXPECT_LT((gt.position_W - p3).norm(), 1e-3);
  // Lying on the belly/knees: the trunk origin stays above the ground by about its half-height.
  EXPECT_GT(gt.position_W.z(), 0.03);
  EXPECT_LT(gt.position_W.z(), 0.15);
  int touching = gt.other_contacts;
  for (bool f : gt.foot_contact) touching += f ? 1 : 0;
  EXPECT_GE(touching, 3);
  // Total ground force carries the weight.
  Eigen::Vector3d total = gt.other_contact_force_W;
  for (const auto& f : gt.foot_force_W) total += f;
  EXPECT_NEAR(total.z(), sim.total_mass_kg() * 9.81, 0.02 * sim.total_mass_kg() * 9.81);
}

TEST_P(Physics, EnergyNeverIncreasesWithoutActuation) {
  SimConfig c = TestConfig(GetParam());
  c.initial.pose = InitialPose::kStanding;
  c.initial.clearance_m = 0.05;
  SimCore sim(c, FlatTerrain(0.8));
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  const double e0 = gt.kinetic_energy_j + gt.potential_energy_j;
  double previous = e0;
  double worst_increase = 0.0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_EQ(sim.Step(), StepStatus::kOk);
    sim.GetGroundTruth(&gt);
    const double e = gt.kinetic_energy_j + gt.potential_energy_j;
    worst_increase = std::max(worst_increase, e - previous);
    previous = e;
  }
  std::printf("energy: start %.4f J, end %.4f J, worst per-tick increase %.2e J\n", e0, previous,
              worst_increase);
  EXPECT_LT(worst_increase, 2e-3);  // integrator error only (accuracy 1e-3), no energy source
  EXPECT_LT(previous, e0 - 1.0);    // the fall dissipated energy
}

TEST_P(Physics, JointPdHoldsTheStandPoseTenSecondsWithoutDrift) {
  SimConfig c = TestConfig(GetParam());
  c.initial.pose = InitialPose::kStanding;
  SimCore sim(c, FlatTerrain(0.8));
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  const double z_pose = gt.position_W.z();  // trunk height of the stand pose with feet on the ground
  const LowCmdInput hold = HoldCommand(kStandQ, 60.0, 2.0);
  RunTicks(&sim, 500, &hold);  // settle 1 s
  sim.GetGroundTruth(&gt);
  const Eigen::Vector3d p1 = gt.position_W;
  RunTicks(&sim, 4500, &hold);  // until 10 s
  sim.GetGroundTruth(&gt);
  std::printf("stand: pose height %.4f m, at 10 s %.4f m, drift 1..10 s %.2e m\n", z_pose, gt.position_W.z(),
              (gt.position_W - p1).norm());
  EXPECT_NEAR(gt.position_W.z(), z_pose, 0.02);
  EXPECT_LT((gt.position_W - p1).norm(), 1e-3);
  EXPECT_LT(gt.velocity_W.norm(), 1e-3);
  EXPECT_GT(gt.quaternion_WB.w(), std::cos(0.02 / 2));  // within 0.02 rad of level
  for (int leg = 0; leg < 4; ++leg) EXPECT_TRUE(gt.foot_contact[leg]) << leg;
  EXPECT_EQ(gt.other_contacts, 0);
}

struct SlopeCase {
  double slope_deg;
  double friction;
};

class SlopeFriction : public ::testing::TestWithParam<std::tuple<SlopeCase, IntegratorCase>> {};

// The folded robot, its joints held by PD (a rigid "block" on feet and knees), placed on a slope.
TEST_P(SlopeFriction, SticksBelowAndSlidesAboveTheFrictionAngle) {
  const SlopeCase sc = std::get<0>(GetParam());
  const double theta = sc.slope_deg * M_PI / 180.0;
  SimConfig c = TestConfig(std::get<1>(GetParam()));
  c.initial.pose = InitialPose::kFolded;
  SimCore sim(c, Slope(theta, sc.friction));
  const LowCmdInput hold = HoldCommand(kFoldedQ, 60.0, 2.0);
  const Eigen::Vector3d downhill(std::cos(theta), 0.0, -std::sin(theta));
  RunTicks(&sim, 250, &hold);  // 0.5 s: settle
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  const Eigen::Vector3d p1 = gt.position_W;
  const double v1 = gt.velocity_W.dot(downhill);
  RunTicks(&sim, 500, &hold);  // 1 s more
  sim.GetGroundTruth(&gt);
  const double moved = (gt.position_W - p1).dot(downhill);
  const double v2 = gt.velocity_W.dot(downhill);
  const double accel = (v2 - v1) / 1.0;
  const double expected = 9.81 * (std::sin(theta) - sc.friction * std::cos(theta));
  std::printf("slope %.0f deg mu %.2f: moved %.4f m, accel %.3f (Coulomb %.3f)\n", sc.slope_deg, sc.friction,
              moved, accel, expected);
  if (std::tan(theta) < sc.friction) {
    EXPECT_LT(std::abs(moved), 1e-3);  // true stiction: no creep
  } else {
    EXPECT_GT(moved, 0.05);
    EXPECT_NEAR(accel, expected, 0.15 * expected + 0.05);
  }
}

INSTANTIATE_TEST_SUITE_P(TwoSlopesTwoFrictions, SlopeFriction,
                         ::testing::Combine(::testing::Values(SlopeCase{10.0, 0.3}, SlopeCase{25.0, 0.3},
                                                              SlopeCase{25.0, 0.7}, SlopeCase{40.0, 0.7}),
                                            ::testing::ValuesIn(kIntegratorCases)),
                         [](const ::testing::TestParamInfo<std::tuple<SlopeCase, IntegratorCase>>& p) {
                           const SlopeCase& sc = std::get<0>(p.param);
                           return "deg" + std::to_string(static_cast<int>(sc.slope_deg)) + "_mu" +
                                  std::to_string(static_cast<int>(std::lround(100 * sc.friction))) + "_" +
                                  std::get<1>(p.param).name;
                         });

TEST_P(Physics, PassiveRobotSettlesInTheValleyWithFeetOnBothPlanes) {
  SimConfig c = TestConfig(GetParam());
  c.initial.pose = InitialPose::kStanding;
  c.initial.align_to_terrain = false;
  c.initial.clearance_m = 0.01;
  SimCore sim(c, LoadTerrain(testing::SourcePath("configs/terrain/v_valley.yaml")));
  RunTicks(&sim, 1500);  // 3 s passive
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  EXPECT_LT(gt.kinetic_energy_j, 1e-3);
  for (int leg = 0; leg < 4; ++leg) {
    ASSERT_TRUE(gt.foot_contact[leg]) << leg;
    const bool right = leg == 0 || leg == 2;  // FR, HR are on the wall rising towards -y
    const Eigen::Vector3d& f = gt.foot_force_W[leg];
    EXPECT_EQ(gt.foot_position_W[leg].y() < 0.0, right) << leg;
    EXPECT_GT(right ? f.y() : -f.y(), 0.1 * f.z()) << "leg " << leg << " force " << f.transpose();
  }
}

// Scripted input: stand PD with a sinusoidal hip target, plus a push; identical for two runs.
void ScriptedRun(SimCore* sim, int ticks, std::vector<GroundTruthOutput>* truth, std::vector<LowStateOutput>* state,
                 bool inject_bad_commands) {
  LowStateOutput ls;
  GroundTruthOutput gt;
  for (int k = 0; k < ticks; ++k) {
    sim->Sense(&ls);
    sim->GetGroundTruth(&gt);
    state->push_back(ls);
    truth->push_back(gt);
    LowCmdInput cmd = HoldCommand(kStandQ, 60.0, 2.0);
    for (int leg = 0; leg < 4; ++leg) cmd.joints[3 * leg + 1].q += 0.2 * std::sin(0.02 * k + leg);
    cmd.tick = ls.tick;
    if (k == 100) sim->Push(Eigen::Vector3d(0.0, 30.0, 0.0), 0.1);
    if (inject_bad_commands && k % 7 == 3) {
      LowCmdInput bad = cmd;
      bad.joints[k % kNumJoints].kp = std::numeric_limits<double>::quiet_NaN();
      EXPECT_EQ(sim->SubmitCommand(bad), CommandCheck::kNonFinite);
    }
    EXPECT_EQ(sim->SubmitCommand(cmd), CommandCheck::kOk);
    ASSERT_EQ(sim->Step(), StepStatus::kOk);
  }
}

bool SameTruth(const GroundTruthOutput& a, const GroundTruthOutput& b) {
  auto same = [](const double* x, const double* y, size_t n) { return std::memcmp(x, y, n * sizeof(double)) == 0; };
  bool ok = a.tick == b.tick && same(a.position_W.data(), b.position_W.data(), 3) &&
            same(a.quaternion_WB.coeffs().data(), b.quaternion_WB.coeffs().data(), 4) &&
            same(a.velocity_W.data(), b.velocity_W.data(), 3) && same(a.omega_W.data(), b.omega_W.data(), 3) &&
            same(a.q.data(), b.q.data(), kNumJoints) && same(a.dq.data(), b.dq.data(), kNumJoints) &&
            a.kinetic_energy_j == b.kinetic_energy_j && a.potential_energy_j == b.potential_energy_j;
  for (int leg = 0; leg < 4; ++leg) {
    ok = ok && same(a.foot_position_W[leg].data(), b.foot_position_W[leg].data(), 3) &&
         same(a.foot_force_W[leg].data(), b.foot_force_W[leg].data(), 3) && a.foot_contact[leg] == b.foot_contact[leg];
  }
  return ok;
}

TEST_P(Physics, LockstepRunsAreBitIdenticalAndRejectedCommandsChangeNothing) {
  SimConfig c = TestConfig(GetParam());
  c.initial.pose = InitialPose::kStanding;
  c.imu.gyro_noise_std_rad_s = 0.01;  // seeded noise must repeat as well
  std::vector<GroundTruthOutput> truth_a, truth_b, truth_c;
  std::vector<LowStateOutput> state_a, state_b, state_c;
  {
    SimCore sim(c, FlatTerrain(0.8));
    ScriptedRun(&sim, 300, &truth_a, &state_a, false);
  }
  {
    SimCore sim(c, FlatTerrain(0.8));
    ScriptedRun(&sim, 300, &truth_b, &state_b, false);
  }
  uint64_t rejected = 0;
  {
    SimCore sim(c, FlatTerrain(0.8));
    ScriptedRun(&sim, 300, &truth_c, &state_c, true);
    rejected = sim.counters().rejected_non_finite;
    EXPECT_EQ(sim.counters().rejected(), rejected);
    EXPECT_EQ(sim.counters().accepted, 300u);
  }
  EXPECT_EQ(rejected, 300u / 7 + (300 % 7 > 3 ? 1 : 0));
  ASSERT_EQ(truth_a.size(), truth_b.size());
  int moving = 0;
  for (size_t k = 0; k < truth_a.size(); ++k) {
    ASSERT_TRUE(SameTruth(truth_a[k], truth_b[k])) << "runs differ at tick " << k;
    ASSERT_TRUE(SameTruth(truth_a[k], truth_c[k])) << "a rejected command changed the physics at tick " << k;
    ASSERT_EQ(std::memcmp(state_a[k].gyro_rad_s.data(), state_b[k].gyro_rad_s.data(), 3 * sizeof(double)), 0);
    if (truth_a[k].velocity_W.norm() > 1e-3) ++moving;
  }
  EXPECT_GT(moving, 50);  // the script really moved the robot
}

TEST(SimCore, EachKindOfBadCommandIsRejectedAndCounted) {
  SimCore sim(TestConfig(), FlatTerrain(0.8));
  LowCmdInput good = HoldCommand(kFoldedQ, 30.0, 1.0);
  LowCmdInput bad = good;
  bad.joints[4].tau = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sim.SubmitCommand(bad), CommandCheck::kNonFinite);
  bad = good;
  bad.joints[0].kp = -1.0;
  EXPECT_EQ(sim.SubmitCommand(bad), CommandCheck::kBadGain);
  bad = good;
  bad.joints[11].kd = 1e4;
  EXPECT_EQ(sim.SubmitCommand(bad), CommandCheck::kBadGain);
  bad = good;
  bad.joints[7].mode = 9;
  EXPECT_EQ(sim.SubmitCommand(bad), CommandCheck::kBadMode);
  bad = good;
  bad.joints[2].tau = 1e5;
  EXPECT_EQ(sim.SubmitCommand(bad), CommandCheck::kBadFeedForward);
  const CommandCounters& n = sim.counters();
  EXPECT_EQ(n.rejected_non_finite, 1u);
  EXPECT_EQ(n.rejected_gain, 2u);
  EXPECT_EQ(n.rejected_mode, 1u);
  EXPECT_EQ(n.rejected_feed_forward, 1u);
  EXPECT_EQ(n.accepted, 0u);
  EXPECT_TRUE(sim.damping_mode());  // nothing accepted yet
  EXPECT_EQ(sim.SubmitCommand(good), CommandCheck::kOk);
  EXPECT_FALSE(sim.damping_mode());
}

TEST(SimCore, StaleCommandFallsBackToDamping) {
  SimConfig c = TestConfig();
  c.command_timeout_s = 0.05;
  SimCore sim(c, FlatTerrain(0.8));
  LowCmdInput cmd = HoldCommand(kFoldedQ, 30.0, 1.0);
  for (int j = 0; j < kNumJoints; ++j) cmd.joints[j].q += 0.3;  // far from the state: large PD torque
  sim.SubmitCommand(cmd);
  LowStateOutput ls;
  for (int k = 0; k < 25; ++k) {  // 0.05 s: still fresh
    ASSERT_EQ(sim.Step(), StepStatus::kOk);
  }
  sim.Sense(&ls);
  EXPECT_FALSE(ls.damping_mode);
  EXPECT_GT(std::abs(ls.tau_est[1]), 3.0);
  ASSERT_EQ(sim.Step(), StepStatus::kOk);
  sim.Sense(&ls);
  EXPECT_TRUE(ls.damping_mode);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(ls.tau_est[j], -c.motor.damping_kd * ls.dq[j], 1e-12) << j;
  }
}

TEST(SimCore, StandingImuReadsGravityReactionInItsOwnFrameWithSeededNoise) {
  SimConfig c = TestConfig();
  c.initial.pose = InitialPose::kStanding;
  c.imu.rpy_in_trunk_rad = Eigen::Vector3d(-M_PI / 2, 0.0, 0.0);  // IMU z along trunk +y... see below
  SimCore sim(c, FlatTerrain(0.8));
  const LowCmdInput hold = HoldCommand(kStandQ, 60.0, 2.0);
  RunTicks(&sim, 500, &hold);
  LowStateOutput ls;
  sim.Sense(&ls);
  // R_BI = Rx(-90 deg): the specific force +g z_B reads R_BI^T (0, 0, g) = (0, -g, 0) in I.
  EXPECT_NEAR(ls.accel_m_s2[0], 0.0, 0.05);
  EXPECT_NEAR(ls.accel_m_s2[1], -9.81, 0.05);
  EXPECT_NEAR(ls.accel_m_s2[2], 0.0, 0.05);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ls.gyro_rad_s[i], 0.0, 1e-3);
  const Eigen::Quaterniond q_WI(ls.imu_quaternion_wxyz[0], ls.imu_quaternion_wxyz[1], ls.imu_quaternion_wxyz[2],
                                ls.imu_quaternion_wxyz[3]);
  EXPECT_NEAR(q_WI.angularDistance(Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()))), 0.0,
              0.02);

  // Noise: seeded, with the configured standard deviation and bias.
  c.imu.rpy_in_trunk_rad.setZero();
  c.imu.accel_noise_std_m_s2 = 0.1;
  c.imu.accel_bias_m_s2 = Eigen::Vector3d(0.0, 0.0, 0.5);
  SimCore noisy(c, FlatTerrain(0.8));
  RunTicks(&noisy, 250, &hold);
  double sum = 0.0, sum2 = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    noisy.Sense(&ls);  // same physical instant, fresh noise each call
    sum += ls.accel_m_s2[0];
    sum2 += ls.accel_m_s2[0] * ls.accel_m_s2[0];
  }
  const double mean = sum / n;
  const double stddev = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(stddev, 0.1, 0.01);
  noisy.Sense(&ls);
  EXPECT_NEAR(ls.accel_m_s2[2], 9.81 + 0.5, 0.5);
}

TEST_P(Physics, PushMovesTheStandingRobotSideways) {
  SimConfig c = TestConfig(GetParam());
  c.initial.pose = InitialPose::kStanding;
  SimCore sim(c, FlatTerrain(0.8));
  const LowCmdInput hold = HoldCommand(kStandQ, 60.0, 2.0);
  RunTicks(&sim, 250, &hold);
  GroundTruthOutput before, during;
  sim.GetGroundTruth(&before);
  sim.Push(Eigen::Vector3d(0.0, 40.0, 0.0), 0.1);
  RunTicks(&sim, 25, &hold);
  sim.GetGroundTruth(&during);
  EXPECT_GT(during.velocity_W.y(), 0.02);
  EXPECT_GT(during.position_W.y(), before.position_W.y());
}


INSTANTIATE_TEST_SUITE_P(Integrators, Physics, ::testing::ValuesIn(kIntegratorCases), CaseName);

}  // namespace
}  // namespace tvmpc::sim

namespace tvmpc::sim {
namespace {

// Geared rotors (optional): the reflected inertia slows a joint's response to a torque step.
// One knee driven by a pure feed-forward torque from rest, robot held in the air (no terrain):
// with rotors the knee's initial acceleration is several times smaller.
double KneeAccelerationFromRest(bool rotors, double blend_s = 0.0, double tau_nm = 1.0) {
  SimConfig c = testing::TestConfig();
  c.rotors.enabled = rotors;
  c.command_blend_s = blend_s;
  c.integrator.method = IntegratorMethod::kRungeKuttaMerson;
  SimCore sim(c, Terrain{});
  Eigen::Matrix<double, kNumJoints, 1> q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = kStandQ[j % 3];
  EXPECT_TRUE(sim.ResetToPose(Eigen::Vector3d(0, 0, 5), Eigen::Quaterniond::Identity(), q));
  LowCmdInput cmd = HoldCommand(kStandQ, 0.0, 0.0);  // zero torque first (the previous command)
  sim.SubmitCommand(cmd);
  EXPECT_EQ(sim.Step(), StepStatus::kOk);
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  const double qd0 = gt.dq[2];
  cmd.joints[2].tau = tau_nm;  // FR knee
  sim.SubmitCommand(cmd);
  EXPECT_EQ(sim.Step(), StepStatus::kOk);  // 2 ms
  sim.GetGroundTruth(&gt);
  return (gt.dq[2] - qd0) / 0.002;
}

TEST(SimCore, GearedRotorsAddReflectedInertia) {
  const double without = KneeAccelerationFromRest(false);
  const double with = KneeAccelerationFromRest(true);
  std::printf("knee acceleration from 1 N*m: %.1f rad/s^2 without rotors, %.1f with\n", without, with);
  EXPECT_GT(without, 0.0);
  EXPECT_GT(with, 0.0);
  // Added effective inertia ~ 9.33^2 * 63e-6 = 5.5e-3 kg m^2 (the shank's own is ~5.7e-4). The joint's
  // dry friction (0.2 N*m, tanh-smoothed) eats part of the 1 N*m at low speed: 30 % tolerance.
  const double added = 1.0 / with - 1.0 / without;
  EXPECT_NEAR(added, 9.33 * 9.33 * 63e-6, 0.3 * 9.33 * 9.33 * 63e-6);
}

}  // namespace
}  // namespace tvmpc::sim

namespace tvmpc::sim {
namespace {

// With command_blend_s = one tick, a torque step ramps in linearly over the tick: the velocity gained in
// that tick is about half of the instantaneous step's: (2.5 - 0.2) / (5 - 0.2) = 0.48 with the 0.2 N*m
// dry friction and a 5 N*m step.
TEST(SimCore, CommandBlendRampsATorqueStepOverTheBlendTime) {
  const double step = KneeAccelerationFromRest(false, 0.0, 5.0);
  const double blended = KneeAccelerationFromRest(false, 0.002, 5.0);
  std::printf("knee velocity gain in one tick: blended/step = %.3f\n", blended / step);
  EXPECT_NEAR(blended / step, 0.48, 0.05);
}

}  // namespace
}  // namespace tvmpc::sim

namespace tvmpc::sim {
namespace {

// The IMU (frame = trunk) reports the trunk orientation and the body-frame specific force for a
// rotated trunk: catches a transposed rotation.
TEST(SimCore, ImuOrientationMatchesGroundTruthForARotatedTrunk) {
  SimConfig c = testing::TestConfig();
  SimCore sim(c, Terrain{});  // in the air, t = 0: orientation only
  Eigen::Matrix<double, kNumJoints, 1> q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = kStandQ[j % 3];
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()));
  ASSERT_TRUE(sim.ResetToPose(Eigen::Vector3d(0, 0, 3), q_WB, q));
  LowStateOutput ls;
  sim.Sense(&ls);
  GroundTruthOutput gt;
  sim.GetGroundTruth(&gt);
  const Eigen::Quaterniond q_imu(ls.imu_quaternion_wxyz[0], ls.imu_quaternion_wxyz[1], ls.imu_quaternion_wxyz[2],
                                 ls.imu_quaternion_wxyz[3]);
  EXPECT_LT(q_imu.angularDistance(q_WB), 1e-9);
  EXPECT_LT(gt.quaternion_WB.angularDistance(q_WB), 1e-9);
  // Standing on flat ground yawed by 1 rad and rolled: gravity reaction in the body frame.
  SimConfig s = testing::TestConfig();
  s.initial.pose = InitialPose::kStanding;
  s.initial.yaw_rad = 1.0;
  SimCore standing(s, Slope(0.0, 0.8));
  const LowCmdInput hold = HoldCommand(kStandQ, 60.0, 2.0);
  RunTicks(&standing, 750, &hold);  // 1.5 s: settled
  standing.Sense(&ls);
  standing.GetGroundTruth(&gt);
  const Eigen::Vector3d f_B = gt.quaternion_WB.toRotationMatrix().transpose() * Eigen::Vector3d(0, 0, 9.81);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ls.accel_m_s2[i], f_B[i], 0.05) << i;
  const Eigen::Quaterniond q_imu2(ls.imu_quaternion_wxyz[0], ls.imu_quaternion_wxyz[1], ls.imu_quaternion_wxyz[2],
                                  ls.imu_quaternion_wxyz[3]);
  EXPECT_LT(q_imu2.angularDistance(gt.quaternion_WB), 1e-9);
}

}  // namespace
}  // namespace tvmpc::sim
