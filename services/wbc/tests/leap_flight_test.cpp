// WbcCore in the leap's flight with leap_flight.joint_space (docs/wbc.md §3): the legs hold their lift-off joints,
// then move on a minimum-jerk path to the landing joints, whose feet sit on the plan's landing footholds seen from the
// plan's last predicted position with the trunk turned as measured when the move starts; PD only, no allocation. Without the option the flight uses the WBC as before.
#include <gtest/gtest.h>

#include <cmath>

#include "common/model/dynamics.hpp"
#include "common/model/leg_kinematics.hpp"
#include "common/service/allocation_counter.hpp"
#include "services/wbc/tests/core_test_support.hpp"

namespace tvmpc::wbc_service {
namespace {

using M = ControlMode;

// Absolute ticks (2 ms) of the flight, on MPC step boundaries (13 ticks): 0.26 s of flight.
constexpr uint64_t kLiftOffTick = 13 * 77;
constexpr uint64_t kTouchdownTick = 13 * 87;

// The landing pose at the end of the plan: 0.4 m ahead, 0.15 m up, pitched 15 deg nose-up.
Eigen::Vector3d LandingPosition() { return Eigen::Vector3d(0.4, 0.0, 0.45); }
Eigen::Quaterniond LandingOrientation() { return Eigen::Quaterniond(Eigen::AngleAxisd(-0.2618, Eigen::Vector3d::UnitY())); }

// A leap plan made at `tick`: all feet in stance until kLiftOffTick and from kTouchdownTick on; the trunk stands at
// (0, 0, 0.30) before the landing and at the landing pose after it; footholds 3 cm ahead of the landing pose's hips,
// 0.26 m down its z axis (a reachable stance that differs from the stand pose).
PlanData LeapPlan(const WbcCore& core, uint64_t tick) {
  const double tick_s = core.tick_s();
  PlanData p;
  p.tick = tick;
  p.dt_s = core.config().planner.mpc_period_ticks * tick_s;
  p.horizon = 32;
  for (int k = 0; k <= p.horizon; ++k) {
    const double t = static_cast<double>(tick) * tick_s + k * p.dt_s;
    const bool landed = t >= static_cast<double>(kTouchdownTick) * tick_s;
    auto& x = p.predicted[static_cast<size_t>(k)];
    x.setZero();
    const Eigen::Quaterniond q = landed ? LandingOrientation() : Eigen::Quaterniond::Identity();
    x.head<3>() = landed ? LandingPosition() : Eigen::Vector3d(0, 0, 0.30);
    x.tail<4>() << q.w(), q.x(), q.y(), q.z();
    if (k == p.horizon) break;
    const double t_mid = t + 0.5 * p.dt_s;
    const bool flying = t_mid >= static_cast<double>(kLiftOffTick) * tick_s && !landed;
    p.stance[static_cast<size_t>(k)] = {!flying, !flying, !flying, !flying};
    for (auto& f : p.force_W[static_cast<size_t>(k)]) f = flying ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0, 0, 22);
  }
  const Eigen::Matrix3d R = LandingOrientation().toRotationMatrix();
  for (int leg = 0; leg < 4; ++leg) {
    const auto l = static_cast<size_t>(leg);
    const Eigen::Vector3d hip_B(leg < 2 ? 0.19 : -0.19, leg % 2 ? 0.11 : -0.11, 0.0);
    p.foothold_W[l] = LandingPosition() + R * (hip_B + Eigen::Vector3d(0.03, 0, -0.26));
    p.swing_duration_s[l] = 0.26;
  }
  return p;
}

WbcConfig FlightConfig() {
  WbcConfig c = testing::TestWbcConfig();
  c.leap_flight.joint_space = true;
  c.leap_flight.hold_fraction = 0.3;
  c.leap_flight.settle_s = 0.03;
  c.leap_flight.leg_extension_m = 0.02;
  return c;
}

struct FlightRun {
  std::vector<Vector12d> q_des, dq_des;  // per tick from kLiftOffTick to kTouchdownTick - 1
  std::vector<double> kp_knee, tau_abs_max;
  int64_t allocations = 0;
  M mode_at_end = M::kPassive;
};

// The trunk's measured pitch in flight (a synthetic input: the leap's flight turns the trunk).
Eigen::Quaterniond FlightOrientation() { return Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY())); }

// The trunk's measured rate in flight with predict_attitude (nose-up, trunk frame).
Eigen::Vector3d FlightRate() { return Eigen::Vector3d(0.0, -0.5, 0.0); }

// Balance with plans, leap request, then the flight; every tick's joints are the stand pose (a synthetic input).
FlightRun RunLeap(WbcCore* core) {
  WbcOutputs out;
  uint64_t tick = testing::BringToBalance(core, &out);
  const int period = core->config().planner.mpc_period_ticks;
  HighCommandInput cmd;
  cmd.sequence = 70;
  cmd.mode = M::kLeap;
  FlightRun run;
  PlanData plan;
  bool requested = false;
  for (; tick < kTouchdownTick; ++tick) {
    WbcInputs in = testing::StandingInputs(core->config(), tick);
    if (tick >= kLiftOffTick) {
      in.body.orientation = FlightOrientation();
      if (core->config().leap_flight.predict_attitude) in.body.omega_B = FlightRate();
    }
    if (tick % static_cast<uint64_t>(period) == 0) {
      plan = LeapPlan(*core, tick);
      in.new_plan = &plan;
      if (!requested) {
        in.new_command = &cmd;
        requested = true;
      }
    }
    const int64_t before = tvmpc::testing::AllocationCount();
    core->Step(in, &out);
    if (tick < kLiftOffTick) continue;
    if (tick > kLiftOffTick + 2) run.allocations += tvmpc::testing::AllocationCount() - before;
    Vector12d q, dq;
    double tau = 0.0;
    for (int j = 0; j < 12; ++j) {
      q(j) = out.motors[static_cast<size_t>(j)].q;
      dq(j) = out.motors[static_cast<size_t>(j)].dq;
      tau = std::max(tau, std::abs(out.motors[static_cast<size_t>(j)].tau));
    }
    run.q_des.push_back(q);
    run.dq_des.push_back(dq);
    run.kp_knee.push_back(out.motors[2].kp);
    run.tau_abs_max.push_back(tau);
  }
  run.mode_at_end = core->mode();
  return run;
}

TEST(LeapFlight, JointPathHoldsThenReachesTheLandingStanceBeforeTouchdown) {
  WbcCore core(FlightConfig());
  const FlightRun run = RunLeap(&core);
  ASSERT_EQ(run.mode_at_end, M::kLeap) << SafetyCauseName(core.last_safety_cause());
  const WbcConfig& c = core.config();
  const double tick_s = core.tick_s();
  const size_t n = run.q_des.size();
  ASSERT_EQ(n, kTouchdownTick - kLiftOffTick);
  const Vector12d stand = testing::StandingInputs(c, 0).joints.q;
  const double flight_s = static_cast<double>(n) * tick_s;
  const auto hold_end = static_cast<size_t>(c.leap_flight.hold_fraction * flight_s / tick_s);
  const auto move_end = static_cast<size_t>((flight_s - c.leap_flight.settle_s) / tick_s);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_EQ(run.kp_knee[i], c.leap_flight.kp_nm_rad(2)) << i;
    EXPECT_EQ(run.tau_abs_max[i], 0.0) << i;  // PD only
  }
  // Held at the lift-off joints, then moving, then at the landing joints.
  for (size_t i = 0; i < hold_end; ++i) EXPECT_LT((run.q_des[i] - stand).norm(), 1e-12) << i;
  const Vector12d target = run.q_des.back();
  EXPECT_GT((target - stand).norm(), 0.05) << "the landing stance differs from the stand pose";
  for (size_t i = move_end + 1; i < n; ++i) EXPECT_LT((run.q_des[i] - target).norm(), 1e-12) << i;
  // The commanded rate is the derivative of the commanded path (central differences, O(h^2) with h = one tick).
  double worst_rate = 0.0, peak_rate = 0.0;
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vector12d fd = (run.q_des[i + 1] - run.q_des[i - 1]) / (2.0 * tick_s);
    worst_rate = std::max(worst_rate, (fd - run.dq_des[i]).cwiseAbs().maxCoeff());
    peak_rate = std::max(peak_rate, run.dq_des[i].cwiseAbs().maxCoeff());
  }
  EXPECT_GT(peak_rate, 1.0);
  EXPECT_LT(worst_rate, 0.01 * peak_rate);
  // Minimum jerk: the peak rate is 15/8 of the mean rate over the move.
  const double move_s = static_cast<double>(move_end - hold_end) * tick_s;
  const double mean_rate = (target - stand).cwiseAbs().maxCoeff() / move_s;
  EXPECT_NEAR(peak_rate / mean_rate, 15.0 / 8.0, 0.05);
  // The landing joints put each foot's sphere centre on its foothold, lifted by the radius and lowered by the extension
  // along the trunk's z axis, for a trunk at the plan's last position turned as measured in flight.
  const PlanData plan = LeapPlan(core, kLiftOffTick);
  const Eigen::Matrix3d R = FlightOrientation().toRotationMatrix();
  for (int leg = 0; leg < 4; ++leg) {
    Eigen::Vector3d p_B;
    Eigen::Matrix3d J;
    ASSERT_EQ(model::LegKinematicsBody(core.robot_model(), leg, target.segment<3>(3 * leg), &p_B, &J),
              model::ModelStatus::kOk);
    const Eigen::Vector3d want = plan.foothold_W[static_cast<size_t>(leg)] +
                                 R.col(2) * (core.robot_model().foot_radius_m - c.leap_flight.leg_extension_m);
    EXPECT_LT((LandingPosition() + R * p_B - want).norm(), 1e-9) << "leg " << leg;
  }
  EXPECT_EQ(run.allocations, 0);
}

// predict_attitude: the landing joints are aimed for the trunk turned by its measured rate until touchdown and by the
// reaction of the move to those joints (base rows of M v unchanged: M_bb dx_b = -M_bj dq at the lift-off pose).
TEST(LeapFlight, PredictedAttitudeIncludesTheRateAndTheLegMovesReaction) {
  WbcConfig config = FlightConfig();
  config.leap_flight.predict_attitude = true;
  WbcCore core(config);
  const FlightRun run = RunLeap(&core);
  ASSERT_EQ(run.mode_at_end, M::kLeap) << SafetyCauseName(core.last_safety_cause());
  WbcCore plain_core(FlightConfig());
  const Vector12d plain = RunLeap(&plain_core).q_des.back();
  const Vector12d target = run.q_des.back();
  EXPECT_GT((target - plain).norm(), 0.01) << "the predicted attitude changes the landing joints";
  EXPECT_EQ(run.allocations, 0);
  // Self-consistency of the fixed point: the attitude implied by `target` puts the feet on the footholds.
  const double tick_s = core.tick_s();
  const auto hold_end = static_cast<size_t>(config.leap_flight.hold_fraction * (kTouchdownTick - kLiftOffTick));
  const double remaining_s = static_cast<double>(kTouchdownTick - kLiftOffTick - hold_end) * tick_s;
  const model::RobotModel& robot = core.robot_model();
  model::RobotData data(robot);
  model::ConfigVector q;
  const Eigen::Quaterniond q_now = FlightOrientation();
  q << 0, 0, 0.30, q_now.w(), q_now.x(), q_now.y(), q_now.z(), testing::StandingInputs(config, 0).joints.q;
  ASSERT_EQ(model::ComputeMassMatrix(robot, data, q), model::ModelStatus::kOk);
  const Vector12d dq = target - testing::StandingInputs(config, 0).joints.q;
  const Eigen::Matrix<double, 6, 1> dx_b =
      -data.M.topLeftCorner<6, 6>().ldlt().solve(data.M.topRightCorner<6, 12>() * dq);
  const Eigen::Vector3d turn = FlightRate() * remaining_s + dx_b.tail<3>();
  EXPECT_GT(std::abs(dx_b(4)), 0.01) << "the leg move turns the trunk about y";
  const Eigen::Matrix3d R = q_now.toRotationMatrix() * Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
  const PlanData plan = LeapPlan(core, kLiftOffTick);
  for (int leg = 0; leg < 4; ++leg) {
    Eigen::Vector3d p_B;
    Eigen::Matrix3d J;
    ASSERT_EQ(model::LegKinematicsBody(robot, leg, target.segment<3>(3 * leg), &p_B, &J), model::ModelStatus::kOk);
    const Eigen::Vector3d want = plan.foothold_W[static_cast<size_t>(leg)] +
                                 R.col(2) * (robot.foot_radius_m - config.leap_flight.leg_extension_m);
    EXPECT_LT((LandingPosition() + R * p_B - want).norm(), 1e-4) << "leg " << leg << " (3 fixed-point iterations: ~2e-5 m)";
  }
}

TEST(LeapFlight, WithoutTheOptionTheFlightUsesTheWbcSwingTasks) {
  WbcConfig config = testing::TestWbcConfig();
  ASSERT_FALSE(config.leap_flight.joint_space);  // the default: behaviour unchanged
  WbcCore core(config);
  const FlightRun run = RunLeap(&core);
  ASSERT_EQ(run.mode_at_end, M::kLeap) << SafetyCauseName(core.last_safety_cause());
  for (size_t i = 0; i < run.kp_knee.size(); ++i) EXPECT_EQ(run.kp_knee[i], config.joint_kp_nm_rad(2)) << i;
  double tau = 0.0;
  for (double t : run.tau_abs_max) tau = std::max(tau, t);
  EXPECT_GT(tau, 0.0) << "the WBC's feed-forward torques";
}

TEST(LeapFlight, ConfigSectionIsOptionalAndChecked) {
  const std::string dir = std::string(TVMPC_SOURCE_DIR) + "/configs/";
  EXPECT_FALSE(LoadWbcConfig(dir + "wbc_with_planner.yaml").leap_flight.joint_space);
  const WbcConfig leap = LoadWbcConfig(dir + "wbc_leap.yaml");
  EXPECT_TRUE(leap.leap_flight.joint_space);
  EXPECT_TRUE(leap.leap_flight.predict_attitude);
  EXPECT_GT(leap.leap_flight.kp_nm_rad.minCoeff(), 0.0);
}

}  // namespace
}  // namespace tvmpc::wbc_service
