// Safety layer: watchdog, e-stop, rejection of bad commands, ramp, latching, dry run, no
// allocation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>

#include "common/service/allocation_counter.hpp"
#include "services/hw_bridge/safety_layer.hpp"

namespace tvmpc::hw {
namespace {

constexpr double kDt = 0.002;

LowCommand StandCommand() {
  LowCommand c;
  for (int i = 0; i < kNumJoints; ++i) {
    MotorCommand& m = c.motors[static_cast<size_t>(i)];
    m.mode = 1;
    m.q = (i % 3 == 0) ? 0.0 : (i % 3 == 1 ? -0.8 : 1.6);
    m.kp = 40.0;
    m.kd = 1.0;
    m.tau = 2.0;
  }
  c.checksum_ok = true;
  return c;
}

struct Harness {
  explicit Harness(SafetyConfig config) : layer(config) {
    for (int i = 0; i < kNumJoints; ++i)
      measured.q[i] = (i % 3 == 2) ? 1.6 : ((i % 3 == 1) ? -0.8 : 0.0);
  }
  // One tick; `command` is sent this tick when not null.
  SafetyOutputs Tick(const LowCommand* command, bool enable = false) {
    now += kDt;
    SafetyInputs in;
    in.now_s = now;
    in.command = command;
    in.command_received_s = now;
    in.estop_engaged = estop;
    in.enable_request = enable;
    in.shutdown_request = shutdown;
    in.measured = &measured;
    layer.Step(in, &out);
    return out;
  }
  SafetyLayer layer;
  JointMeasurements measured;
  SafetyOutputs out;
  double now = 0.0;
  bool estop = false;
  bool shutdown = false;
};

SafetyConfig TestConfig() {
  SafetyConfig c;
  c.cmd_timeout_s = 0.01;  // 5 ticks
  c.enable_ramp_s = 0.1;   // 50 ticks
  return c;
}

void ExpectDamping(const SafetyOutputs& out, const SafetyConfig& config) {
  EXPECT_EQ(out.mode, SafetyMode::kDamping);
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(out.commands.kp[i], 0.0);
    EXPECT_EQ(out.commands.tau_ff[i], 0.0);
    EXPECT_EQ(out.commands.kd[i], config.damping_kd[i % 3]);
  }
  for (bool on : out.commands.leg_enabled) EXPECT_TRUE(on);
}

TEST(SafetyLayer, StartsDisabledAndNeedsExplicitEnable) {
  Harness h(TestConfig());
  const LowCommand cmd = StandCommand();
  for (int k = 0; k < 10; ++k) {
    const SafetyOutputs out = h.Tick(&cmd);
    EXPECT_EQ(out.mode, SafetyMode::kDisabled);
    for (bool on : out.commands.leg_enabled) EXPECT_FALSE(on);
    EXPECT_EQ(out.commands.kp.norm() + out.commands.kd.norm() + out.commands.tau_ff.norm(), 0.0);
  }
  EXPECT_EQ(h.Tick(&cmd, true).mode, SafetyMode::kEnabling);
}

TEST(SafetyLayer, RampThenActive) {
  Harness h(TestConfig());
  const LowCommand cmd = StandCommand();
  h.Tick(&cmd, true);
  double last_kp = -1.0;
  for (int k = 0; k < 49; ++k) {
    const SafetyOutputs out = h.Tick(&cmd);
    ASSERT_EQ(out.mode, SafetyMode::kEnabling) << "tick " << k;
    EXPECT_GT(out.commands.kp[1], last_kp);
    EXPECT_LT(out.commands.kp[1], 40.0);
    EXPECT_LE(std::abs(out.commands.tau_ff[1]), 2.0);
    EXPECT_NEAR(out.commands.kd[1], 1.0, 1e-12);  // blend of damping_kd 1 and commanded 1
    last_kp = out.commands.kp[1];
  }
  const SafetyOutputs out = h.Tick(&cmd);
  EXPECT_EQ(out.mode, SafetyMode::kActive);
  EXPECT_EQ(out.commands.kp[1], 40.0);
  EXPECT_EQ(out.commands.q_des[2], 1.6);
  EXPECT_EQ(out.commands.tau_ff[2], 2.0);
}

TEST(SafetyLayer, WatchdogDampsWithinOneTickAndLatches) {
  const SafetyConfig config = TestConfig();
  Harness h(config);
  const LowCommand cmd = StandCommand();
  h.Tick(&cmd, true);
  for (int k = 0; k < 60; ++k) h.Tick(&cmd);
  ASSERT_EQ(h.out.mode, SafetyMode::kActive);
  // The publisher stops. Deadline 10 ms = 5 ticks of 2 ms: ticks 1..5 still active, tick 6 damps.
  int damped_at = -1;
  for (int k = 1; k <= 10 && damped_at < 0; ++k) {
    if (h.Tick(nullptr).mode == SafetyMode::kDamping) damped_at = k;
  }
  const int deadline_ticks = static_cast<int>(std::floor(config.cmd_timeout_s / kDt + 1e-9));
  EXPECT_EQ(damped_at, deadline_ticks + 1);
  ExpectDamping(h.out, config);
  EXPECT_NE(h.out.faults & fault::kCmdTimeout, 0U);
  // Commands resume: still damping (latched) until an explicit enable.
  for (int k = 0; k < 20; ++k) ExpectDamping(h.Tick(&cmd), config);
  EXPECT_EQ(h.Tick(&cmd, true).mode, SafetyMode::kEnabling);
  EXPECT_EQ(h.out.faults, 0U);
}

TEST(SafetyLayer, EstopAndShutdownDamp) {
  const SafetyConfig config = TestConfig();
  Harness h(config);
  const LowCommand cmd = StandCommand();
  h.Tick(&cmd, true);
  h.estop = true;
  ExpectDamping(h.Tick(&cmd), config);
  EXPECT_NE(h.out.faults & fault::kEstop, 0U);
  // Enable refused while the e-stop is engaged; released, the motors stay damped until enabled.
  ExpectDamping(h.Tick(&cmd, true), config);
  EXPECT_EQ(h.layer.counters().enable_requests_refused, 1U);
  h.estop = false;
  ExpectDamping(h.Tick(&cmd), config);
  EXPECT_EQ(h.Tick(&cmd, true).mode, SafetyMode::kEnabling);
  h.shutdown = true;
  ExpectDamping(h.Tick(&cmd), config);
  EXPECT_NE(h.out.faults & fault::kShutdown, 0U);
}

TEST(SafetyLayer, BadCommandsAreRejectedAndNeverUsed) {
  const SafetyConfig config = TestConfig();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* name;
    void (*mutate)(LowCommand*, double, double);
  };
  const Case cases[] = {
      {"nan q", [](LowCommand* c, double n, double) { c->motors[4].q = n; }},
      {"inf tau", [](LowCommand* c, double, double i) { c->motors[0].tau = i; }},
      {"kp too high", [](LowCommand* c, double, double) { c->motors[7].kp = 1000.0; }},
      {"negative kd", [](LowCommand* c, double, double) { c->motors[2].kd = -1.0; }},
      {"torque too high", [](LowCommand* c, double, double) { c->motors[5].tau = 30.0; }},
      {"q beyond soft limit", [](LowCommand* c, double, double) { c->motors[8].q = 3.5; }},
      {"bad mode", [](LowCommand* c, double, double) { c->motors[1].mode = 7; }},
      {"bad checksum", [](LowCommand* c, double, double) { c->checksum_ok = false; }},
  };
  for (const Case& test : cases) {
    Harness h(config);
    const LowCommand good = StandCommand();
    h.Tick(&good, true);
    for (int k = 0; k < 60; ++k) h.Tick(&good);
    ASSERT_EQ(h.out.mode, SafetyMode::kActive) << test.name;
    LowCommand bad = good;
    bad.motors[3].kp = 33.0;  // marker: must never appear in the output
    test.mutate(&bad, nan, inf);
    const SafetyOutputs out = h.Tick(&bad);
    ExpectDamping(out, config);
    for (int i = 0; i < kNumJoints; ++i) {
      EXPECT_TRUE(std::isfinite(out.commands.q_des[i]) && std::isfinite(out.commands.tau_ff[i]))
          << test.name;
    }
    EXPECT_EQ(h.layer.counters().commands_rejected, 1U) << test.name;
    EXPECT_NE(out.faults & (fault::kInvalidCommand | fault::kBadChecksum), 0U) << test.name;
  }
}

TEST(SafetyLayer, SoftLimitOfMeasuredJointDamps) {
  const SafetyConfig config = TestConfig();
  Harness h(config);
  const LowCommand cmd = StandCommand();
  h.Tick(&cmd, true);
  h.Tick(&cmd);
  h.measured.q[5] = config.q_max_rad[2] + 0.01;  // FL knee beyond its soft limit
  ExpectDamping(h.Tick(&cmd), config);
  EXPECT_NE(h.out.faults & fault::kSoftLimit, 0U);
  EXPECT_EQ(h.Tick(&cmd, true).mode, SafetyMode::kDamping);  // refused: still outside
  h.measured.q[5] = 1.6;
  EXPECT_EQ(h.Tick(&cmd, true).mode, SafetyMode::kEnabling);
}

TEST(SafetyLayer, DryRunNeverEnables) {
  SafetyConfig config = TestConfig();
  config.dry_run = true;
  config.enable_on_start = true;
  Harness h(config);
  const LowCommand cmd = StandCommand();
  for (int k = 0; k < 100; ++k) {
    const SafetyOutputs out = h.Tick(&cmd, k % 10 == 0);
    ASSERT_EQ(out.mode, SafetyMode::kDisabled);
    for (bool on : out.commands.leg_enabled) ASSERT_FALSE(on);
    ASSERT_EQ(out.commands.kp.norm() + out.commands.kd.norm() + out.commands.tau_ff.norm(), 0.0);
  }
}

TEST(SafetyLayer, EnableOnStartEnablesOnceOnly) {
  SafetyConfig config = TestConfig();
  config.enable_on_start = true;
  Harness h(config);
  const LowCommand cmd = StandCommand();
  EXPECT_EQ(h.Tick(nullptr).mode, SafetyMode::kDisabled);
  EXPECT_EQ(h.Tick(&cmd).mode, SafetyMode::kEnabling);
  h.estop = true;
  h.Tick(&cmd);
  h.estop = false;
  for (int k = 0; k < 10; ++k) EXPECT_EQ(h.Tick(&cmd).mode, SafetyMode::kDamping);
}

TEST(SafetyLayer, StepDoesNotAllocate) {
  Harness h(TestConfig());
  const LowCommand cmd = StandCommand();
  h.Tick(&cmd, true);
  const int64_t allocations_before = tvmpc::testing::AllocationCount();
  for (int k = 0; k < 200; ++k) h.Tick(k < 100 ? &cmd : nullptr);
  EXPECT_EQ(tvmpc::testing::AllocationCount() - allocations_before, 0);
}

}  // namespace
}  // namespace tvmpc::hw
