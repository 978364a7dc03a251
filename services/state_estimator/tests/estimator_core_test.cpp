// The estimator core driven with plain structs built from the real URDF model: a standing robot
// gives the right height and feet, NaN samples are rejected and counted, the plan's timing sets
// the contact trust, message translation keeps every field, and Step does not allocate.
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "common/model/leg_kinematics.hpp"
#include "common/model/robot_model.hpp"
#include "common/service/allocation_counter.hpp"
#include "services/state_estimator/estimator_config.hpp"
#include "services/state_estimator/estimator_core.hpp"
#include "services/state_estimator/msg_translation.hpp"

namespace tvmpc::estimator {
namespace {

const std::string kSource = TVMPC_SOURCE_DIR;

struct Fixture : ::testing::Test {
  EstimatorConfig cfg = LoadEstimatorConfig(kSource + "/configs/state_estimator.yaml");
  model::RobotModel robot = model::LoadRobotModel(cfg.robot_model);

  EstimatorInputs StandingInputs(uint64_t tick) const {
    EstimatorInputs in;
    in.tick = tick;
    in.stamp_ns = tick * 2'000'000ull;
    for (int leg = 0; leg < 4; ++leg) {
      in.q[3 * leg] = 0.0;
      in.q[3 * leg + 1] = -0.8;
      in.q[3 * leg + 2] = 1.6;
    }
    in.imu.accel_I = Eigen::Vector3d(0, 0, 9.81);
    return in;
  }
};

TEST_F(Fixture, StandingRobotHeightFeetAndPlane) {
  EstimatorCore core(robot, cfg);
  BodyEstimate e;
  core.Step(StandingInputs(0), &e);
  EXPECT_EQ(e.status, EstimateStatus::kInitializing);
  for (uint64_t k = 1; k < 500; ++k) core.Step(StandingInputs(k), &e);
  EXPECT_EQ(e.status, EstimateStatus::kOk);
  EXPECT_EQ(e.tick, 499u);
  // Height: the feet's contact points are on z = 0.
  Eigen::Vector3d p_B;
  Eigen::Matrix3d J;
  model::LegKinematicsBody(robot, 0, Eigen::Vector3d(0, -0.8, 1.6), &p_B, &J);
  EXPECT_NEAR(e.position_W.z(), robot.foot_radius_m - p_B.z(), 1e-6);
  EXPECT_LT(e.velocity_W.norm(), 1e-6);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(e.foot_position_W[leg].z(), robot.foot_radius_m, 1e-6);
    EXPECT_DOUBLE_EQ(e.contact[leg], 1.0);  // no plan: all stance
  }
  EXPECT_NEAR(e.terrain.normal.z(), 1.0, 1e-9);
  EXPECT_NEAR(e.terrain.offset, 0.0, 1e-6);
  EXPECT_GT(e.terrain.quality, 0.9);
}

TEST_F(Fixture, NanSamplesAreRejectedAndCounted) {
  EstimatorCore core(robot, cfg);
  BodyEstimate e;
  for (uint64_t k = 0; k < 10; ++k) core.Step(StandingInputs(k), &e);
  const Eigen::Vector3d before = e.position_W;
  EstimatorInputs bad = StandingInputs(10);
  bad.dq[4] = std::numeric_limits<double>::quiet_NaN();
  core.Step(bad, &e);
  EXPECT_EQ(e.status, EstimateStatus::kRejectedNan);
  EXPECT_EQ(e.tick, 10u);
  EXPECT_EQ(e.position_W, before);
  EXPECT_EQ(core.counters().rejected_nan, 1);
  bad = StandingInputs(11);
  bad.imu.q_WI.coeffs().setZero();  // not a rotation
  core.Step(bad, &e);
  EXPECT_EQ(core.counters().rejected_nan, 2);
  core.Step(StandingInputs(12), &e);
  EXPECT_EQ(e.status, EstimateStatus::kOk);
  BodyEstimate stale;
  core.MarkStale(&stale);
  EXPECT_EQ(stale.status, EstimateStatus::kStaleInput);
  EXPECT_EQ(stale.tick, 12u);
}

TEST_F(Fixture, PlanTimingSetsContactTrustUntilItIsTooOld) {
  EstimatorCore core(robot, cfg);
  BodyEstimate e;
  EstimatorInputs in = StandingInputs(100);
  in.has_plan_timing = true;
  in.plan_tick = 100;
  in.plan_timing.stance_duration_s = {0.13, 0.13, 0.13, 0.13};
  in.plan_timing.swing_duration_s = {0.13, 0.13, 0.13, 0.13};
  in.plan_timing.phase = {0.5, 0.5, 0.5, 0.5};
  in.plan_timing.in_swing = {false, true, true, false};
  core.Step(in, &e);
  EXPECT_DOUBLE_EQ(e.contact[0], 1.0);
  EXPECT_DOUBLE_EQ(e.contact[1], 0.0);
  EXPECT_DOUBLE_EQ(e.contact[2], 0.0);
  EXPECT_DOUBLE_EQ(e.contact[3], 1.0);
  in.tick = 100 + static_cast<uint64_t>(cfg.plan_timeout_s / cfg.tick_s) + 1;  // plan too old
  core.Step(in, &e);
  for (int leg = 0; leg < 4; ++leg) EXPECT_DOUBLE_EQ(e.contact[leg], 1.0);
}

TEST_F(Fixture, TranslationKeepsEveryField) {
  msg::LowState low{};
  for (int i = 0; i < 12; ++i) {
    low.motors[i].q = 0.1 * i;
    low.motors[i].dq = -0.2 * i;
  }
  low.tick = 77;
  low.stamp_ns = 123456;
  low.imu.quaternion[0] = 1.0;
  low.imu.gyroscope[1] = 0.5;
  low.imu.accelerometer[2] = 9.8;
  EstimatorInputs in;
  FromMsg(low, &in);
  EXPECT_EQ(in.tick, 77u);
  EXPECT_DOUBLE_EQ(in.q[11], 1.1);
  EXPECT_DOUBLE_EQ(in.dq[3], -0.6);
  EXPECT_DOUBLE_EQ(in.imu.gyro_I.y(), 0.5);
  EXPECT_DOUBLE_EQ(in.imu.accel_I.z(), 9.8);
  BodyEstimate e;
  e.tick = 5;
  e.position_W = Eigen::Vector3d(1, 2, 3);
  e.q_WB = Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5);
  e.foot_velocity_W[3] = Eigen::Vector3d(7, 8, 9);
  e.contact = {0.1, 0.2, 0.3, 0.4};
  e.terrain.offset = 0.25;
  e.status = EstimateStatus::kRejectedNan;
  msg::BodyState out{};
  ToMsg(e, &out);
  EXPECT_EQ(out.tick, 5u);
  EXPECT_DOUBLE_EQ(out.position[2], 3.0);
  EXPECT_DOUBLE_EQ(out.quaternion[3], 0.5);
  EXPECT_DOUBLE_EQ(out.foot_velocity_world[11], 9.0);
  EXPECT_DOUBLE_EQ(out.contact_estimate[2], 0.3);
  EXPECT_DOUBLE_EQ(out.terrain.offset, 0.25);
  EXPECT_EQ(out.status, static_cast<uint32_t>(msg::BodyStatus::kRejectedNan));
}

TEST_F(Fixture, StepDoesNotAllocateAfterWarmUp) {
  EstimatorCore core(robot, cfg);
  BodyEstimate e;
  for (uint64_t k = 0; k < 5; ++k) core.Step(StandingInputs(k), &e);
  std::vector<EstimatorInputs> inputs;
  for (uint64_t k = 5; k < 200; ++k) inputs.push_back(StandingInputs(k));
  const int64_t before = tvmpc::testing::AllocationCount();
  const int64_t heap = tvmpc::testing::HeapAllocationCount();
  for (const auto& in : inputs) core.Step(in, &e);
  EXPECT_EQ(tvmpc::testing::AllocationCount() - before, 0);
  if (heap >= 0) {
    EXPECT_EQ(tvmpc::testing::HeapAllocationCount() - heap, 0);  // Eigen temporaries too
  }
}

TEST(EstimatorConfig, BadValuesAreClearErrors) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/bad_estimator.yaml";
  std::string text;
  {
    std::ifstream in(kSource + "/configs/state_estimator.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  auto write_and_load = [&](const std::string& from, const std::string& to) -> std::string {
    std::string t = text;
    const auto pos = t.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    t.replace(pos, from.size(), to);
    std::ofstream(path) << t;
    try {
      LoadEstimatorConfig(path);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(write_and_load("ramp_fraction: 0.2", "ramp_fraction: 0.7").find("contact.ramp_fraction"),
            std::string::npos);
  EXPECT_NE(write_and_load("process_noise_foot: 0.002", "process_noise_foot: -1").find("kalman.process_noise_foot"),
            std::string::npos);
  EXPECT_NE(write_and_load("tick_s: 0.002", "tick_s: 0.002\ntypo_key: 1").find("unknown key"), std::string::npos);
}

}  // namespace
}  // namespace tvmpc::estimator
