#include "services/wbc/tests/core_test_support.hpp"

namespace tvmpc::wbc_service::testing {

WbcConfig TestWbcConfig() { return LoadWbcConfig(std::string(TVMPC_SOURCE_DIR) + "/configs/wbc.yaml"); }

WbcInputs StandingInputs(const WbcConfig& config, uint64_t tick, double z) {
  WbcInputs in;
  in.tick = tick;
  for (int leg = 0; leg < 4; ++leg) in.joints.q.segment<3>(3 * leg) = config.stand_q_rad;
  in.joints.dq.setZero();
  in.has_body_state = true;
  in.body.tick = tick;
  in.body.position_W = Eigen::Vector3d(0, 0, z);
  return in;
}

uint64_t BringToBalance(WbcCore* core, WbcOutputs* out) {
  uint64_t tick = 0;
  HighCommandInput cmd;
  cmd.sequence = 1;
  cmd.mode = ControlMode::kStandUp;
  WbcInputs in = StandingInputs(core->config(), tick);
  in.new_command = &cmd;
  core->Step(in, out);
  const auto ticks = static_cast<uint64_t>(core->config().stand_up.duration_s * core->config().rate_hz) + 2;
  for (uint64_t i = 0; i < ticks; ++i) core->Step(StandingInputs(core->config(), ++tick), out);
  cmd.sequence = 2;
  cmd.mode = ControlMode::kBalance;
  in = StandingInputs(core->config(), ++tick);
  in.new_command = &cmd;
  core->Step(in, out);
  return tick + 1;
}

}  // namespace tvmpc::wbc_service::testing
