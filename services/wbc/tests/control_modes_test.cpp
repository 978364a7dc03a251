// The mode transition table (every ordered pair) and its enforcement by WbcCore.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "services/wbc/control_modes.hpp"
#include "services/wbc/tests/core_test_support.hpp"

namespace tvmpc::wbc_service {
namespace {

using M = ControlMode;

TEST(ControlModes, TableHasExactlyTheDocumentedEdges) {
  // docs/wbc.md, "Modes and transitions". Passive and damping are reachable from every mode.
  const std::set<std::pair<M, M>> allowed = {
      {M::kPassive, M::kStandUp},        {M::kPassive, M::kRecoveryStand}, {M::kStandUp, M::kBalance},
      {M::kStandUp, M::kLieDown},        {M::kBalance, M::kLocomotion},    {M::kBalance, M::kLeap},
      {M::kBalance, M::kLieDown},        {M::kBalance, M::kRecoveryStand}, {M::kLocomotion, M::kBalance},
      {M::kLocomotion, M::kLeap},        {M::kLocomotion, M::kRecoveryStand}, {M::kLeap, M::kBalance},
      {M::kLeap, M::kLocomotion},      {M::kLeap, M::kRecoveryStand},     {M::kRecoveryStand, M::kBalance}, {M::kRecoveryStand, M::kLieDown},
      {M::kLieDown, M::kStandUp}};
  int count = 0;
  for (int a = 0; a < kNumModes; ++a) {
    for (int b = 0; b < kNumModes; ++b) {
      const M from = static_cast<M>(a), to = static_cast<M>(b);
      const bool expected = a != b && (to == M::kPassive || to == M::kDamping || allowed.count({from, to}) > 0);
      EXPECT_EQ(TransitionAllowed(from, to), expected) << ModeName(from) << " -> " << ModeName(to);
      count += TransitionAllowed(from, to);
    }
  }
  EXPECT_EQ(count, 17 + 7 + 7 - 0);  // table edges + 7 sources each for passive and damping
}

TEST(ControlModes, CoreRefusesInvalidRequestsAndReportsWhy) {
  WbcCore core(testing::TestWbcConfig());
  WbcOutputs out;
  HighCommandInput cmd;
  cmd.sequence = 1;
  cmd.mode = M::kBalance;  // passive -> balance: not an edge
  WbcInputs in = testing::StandingInputs(core.config(), 0);
  in.new_command = &cmd;
  core.Step(in, &out);
  EXPECT_TRUE(out.request_refused);
  EXPECT_EQ(out.refused_request, M::kBalance);
  EXPECT_STREQ(out.refuse_reason, "transition not in the table");
  EXPECT_EQ(core.mode(), M::kPassive);

  cmd.sequence = 2;
  cmd.mode = M::kStandUp;
  in = testing::StandingInputs(core.config(), 1);
  in.new_command = &cmd;
  core.Step(in, &out);
  EXPECT_FALSE(out.request_refused);
  EXPECT_EQ(core.mode(), M::kStandUp);

  cmd.sequence = 3;
  cmd.mode = M::kBalance;  // edge exists, but the stand up has just begun
  in = testing::StandingInputs(core.config(), 2);
  in.new_command = &cmd;
  core.Step(in, &out);
  EXPECT_TRUE(out.request_refused);
  EXPECT_STREQ(out.refuse_reason, "stand up not finished");
  EXPECT_EQ(core.counters().refused_requests, 2u);

  // The same sequence number again is not a new command.
  core.Step(in, &out);
  EXPECT_FALSE(out.request_refused);
}

TEST(ControlModes, LocomotionNeedsAFreshPlan) {
  WbcCore core(testing::TestWbcConfig());
  WbcOutputs out;
  uint64_t tick = testing::BringToBalance(&core, &out);
  ASSERT_EQ(core.mode(), M::kBalance);
  HighCommandInput cmd;
  cmd.sequence = 10;
  cmd.mode = M::kLocomotion;
  WbcInputs in = testing::StandingInputs(core.config(), tick);
  in.new_command = &cmd;
  core.Step(in, &out);
  EXPECT_TRUE(out.request_refused);
  EXPECT_STREQ(out.refuse_reason, "no fresh MpcPlan_");
  EXPECT_EQ(core.mode(), M::kBalance);
}

}  // namespace
}  // namespace tvmpc::wbc_service
