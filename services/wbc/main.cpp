// tvmpc_wbc_service: the whole-body controller on the DDS bus. Wiring only: config, endpoints and
// the loop; the logic is in WbcCore (docs/wbc.md).
//
// Reads rt/<robot>/{body_state, low_state, mpc_plan, high_cmd}, writes rt/<robot>/low_cmd.
// Loop: one control tick per BodyState_ (tick k). The newest LowState_ gives the joints (in
// lockstep it waits, bounded, for LowState_ tick >= k). With --lockstep and planner.expected, on
// ticks with k % mpc_period_ticks == 0 it waits up to planner.wait_timeout_s for the MpcPlan_ of
// tick k (a timeout is logged and counted; the core then follows the old plan within its grace
// time); it does not wait in passive or damping (the plan cannot change the output) nor, before the
// first plan, for an estimate whose status is not ok (the planner does not plan on it). LowCmd_
// tick k is published with its checksum. The loop time in the heartbeat excludes these waits (compute time of the tick). With no BodyState_ for
// safety.body_state_timeout_s, the core is stepped on the newest LowState_ tick so that its
// staleness rule applies (damping).
// Diagnostics counters: 0 mode, 1 safety trips, 2 last safety cause, 3 refused requests,
// 4 plans received, 5 late-plan ticks, 6 torque-clamp ticks, 7 plan wait timeouts.
// Exit status: 0 after SIGINT/SIGTERM, 1 setup error.
#include <iostream>
#include <string>

#include "common/dds/dds.hpp"
#include "common/service/clock.hpp"
#include "common/service/heartbeat.hpp"
#include "common/service/options.hpp"
#include "common/service/shutdown_signal.hpp"
#include "services/wbc/msg_translation.hpp"
#include "services/wbc/wbc_config.hpp"
#include "services/wbc/wbc_core.hpp"

namespace tvmpc::wbc_service {
namespace {

msg::Lifecycle LifecycleOf(ControlMode mode) {
  switch (mode) {
    case ControlMode::kPassive: return msg::Lifecycle::kInactive;
    case ControlMode::kDamping: return msg::Lifecycle::kDegraded;
    default: return msg::Lifecycle::kActive;
  }
}

int Run(const service::Options& options, const WbcConfig& cfg, bool lockstep) {
  const service::Logger log = service::MakeLogger(options);
  service::ShutdownSignal shutdown;
  WbcCore core(cfg);

  dds::Participant participant(options.domain);
  using msg::TopicName;
  namespace t = msg::topic;
  dds::Topic<msg::BodyState> body_topic(participant, TopicName(options.robot, t::kBodyState));
  dds::Topic<msg::LowState> state_topic(participant, TopicName(options.robot, t::kLowState));
  dds::Topic<msg::MpcPlan> plan_topic(participant, TopicName(options.robot, t::kMpcPlan));
  dds::Topic<msg::HighCmd> cmd_topic(participant, TopicName(options.robot, t::kHighCmd));
  dds::Topic<msg::LowCmd> low_cmd_topic(participant, TopicName(options.robot, t::kLowCmd));
  dds::Reader<msg::BodyState> body_reader(participant, body_topic, dds::TopicQos(t::kBodyState, lockstep, false), 64);
  dds::Reader<msg::LowState> state_reader(participant, state_topic, dds::TopicQos(t::kLowState, lockstep, false), 64);
  dds::Reader<msg::MpcPlan> plan_reader(participant, plan_topic, dds::TopicQos(t::kMpcPlan, lockstep, false), 4);
  dds::Reader<msg::HighCmd> cmd_reader(participant, cmd_topic, dds::TopicQos(t::kHighCmd, lockstep, false));
  dds::Writer<msg::LowCmd> low_cmd_writer(participant, low_cmd_topic, dds::TopicQos(t::kLowCmd, lockstep, true));
  const double tick_s = core.tick_s();
  service::Heartbeat heartbeat(participant, options.robot, options.service_name, 0.5, tick_s * 1e6);
  heartbeat.SetState(msg::Lifecycle::kInactive);
  heartbeat.PublishNow();
  log.Info("started", {{"mode", lockstep ? "lockstep" : "realtime"}, {"rate_hz", cfg.rate_hz},
                       {"planner_expected", cfg.planner.expected}, {"domain", options.domain},
                       {"urdf", cfg.robot_model.urdf_file}});

  msg::BodyState body_msg{};
  msg::LowState state_msg{};
  msg::MpcPlan plan_msg{};
  msg::HighCmd cmd_msg{};
  msg::LowCmd low_cmd{};
  WbcInputs in;
  WbcOutputs out;
  PlanData plan;
  HighCommandInput command;
  bool have_low_state = false;
  int64_t plan_wait_timeouts = 0;
  const auto body_timeout_ns = static_cast<int64_t>(cfg.safety.body_state_timeout_s * 1e9);
  int64_t last_body_ns = service::MonotonicNs();
  bool answered_any = false;
  uint64_t last_answered_tick = 0;

  while (!shutdown.requested()) {
    heartbeat.Update();
    if (state_reader.TakeLatest(&state_msg)) have_low_state = true;
    const bool got_body = body_reader.WaitForData(20'000'000) && body_reader.TakeLatest(&body_msg);
    const int64_t start_ns = service::MonotonicNs();
    if (got_body && answered_any && body_msg.tick == last_answered_tick) {
      low_cmd_writer.Write(low_cmd);  // the same tick again (a re-sent estimate): answer it once more
      continue;
    }
    if (got_body) {
      last_body_ns = start_ns;
      in.has_body_state = true;
      FromMsg(body_msg, &in.body);
    } else if (!(have_low_state && start_ns - last_body_ns > body_timeout_ns && in.has_body_state)) {
      continue;  // nothing to do yet (no estimate has ever arrived, or it is not late yet)
    }
    int64_t waited_ns = 0;  // time spent waiting for inputs: not part of the loop time
    if (state_reader.TakeLatest(&state_msg)) have_low_state = true;
    if (lockstep && got_body && (!have_low_state || state_msg.tick < body_msg.tick)) {
      // The low_state of this tick precedes the estimate; wait if it is not here yet.
      const int64_t wait_start = service::MonotonicNs();
      const int64_t deadline = start_ns + 1'000'000'000;
      while ((!have_low_state || state_msg.tick < body_msg.tick) && service::MonotonicNs() < deadline &&
             !shutdown.requested()) {
        if (state_reader.WaitForData(10'000'000) && state_reader.TakeLatest(&state_msg)) have_low_state = true;
      }
      waited_ns += service::MonotonicNs() - wait_start;
    }
    if (!have_low_state) continue;
    in.tick = got_body ? body_msg.tick : state_msg.tick;
    FromMsg(state_msg, &in.joints);

    in.new_command = nullptr;
    if (cmd_reader.TakeLatest(&cmd_msg)) {
      FromMsg(cmd_msg, &command);
      in.new_command = &command;
    }
    in.new_plan = nullptr;
    bool plan_taken = plan_reader.TakeLatest(&plan_msg);
    const auto period = static_cast<uint64_t>(cfg.planner.mpc_period_ticks);
    // Waits only where the plan can change the output and can come. Not in passive (zero torque whatever
    // the plan; passive leads only to interpolations, and every due tick of those is waited for before a
    // WBC mode can use a plan) nor in damping (latched until a passive request). Not before the first
    // plan for an estimate that is not ok: the planner neither plans on it nor has a plan to shift.
    const bool plan_coming = got_body && (body_msg.status == static_cast<uint32_t>(msg::BodyStatus::kOk) ||
                                          core.counters().plans_received > 0 || plan_taken);
    const bool plan_matters = core.mode() != ControlMode::kDamping && core.mode() != ControlMode::kPassive;
    if (lockstep && cfg.planner.expected && in.tick % period == 0 && plan_matters && plan_coming &&
        !(plan_taken && plan_msg.tick >= in.tick)) {
      const int64_t wait_start = service::MonotonicNs();
      const int64_t deadline = wait_start + static_cast<int64_t>(cfg.planner.wait_timeout_s * 1e9);
      while (!(plan_taken && plan_msg.tick >= in.tick) && service::MonotonicNs() < deadline && !shutdown.requested()) {
        heartbeat.Update();
        if (plan_reader.WaitForData(10'000'000) && plan_reader.TakeLatest(&plan_msg)) plan_taken = true;
      }
      if (!(plan_taken && plan_msg.tick >= in.tick)) {
        ++plan_wait_timeouts;
        log.Warn("no mpc_plan for a due tick", {{"tick", in.tick}, {"waited_s", cfg.planner.wait_timeout_s}});
      }
      waited_ns += service::MonotonicNs() - wait_start;
    }
    if (plan_taken) {
      FromMsg(plan_msg, &plan);
      in.new_plan = &plan;
    }

    core.Step(in, &out);
    ToMsg(out, static_cast<uint64_t>(service::WallNs()), &low_cmd);
    low_cmd_writer.Write(low_cmd);
    answered_any = true;
    last_answered_tick = out.tick;

    if (out.safety_trip != SafetyCause::kNone) {
      const std::string text = std::string("safety: ") + SafetyCauseName(out.safety_trip) + ": damping";
      log.Error(text, {{"tick", out.tick}, {"joint", out.fault_joint}, {"value", out.fault_value}});
      heartbeat.SetError(text);
    }
    if (out.request_refused) {
      log.Warn("mode request refused", {{"from", ModeName(core.mode())}, {"to", ModeName(out.refused_request)},
                                        {"reason", out.refuse_reason}, {"tick", out.tick}});
      heartbeat.SetError(std::string("refused ") + ModeName(out.refused_request) + ": " + out.refuse_reason);
    }
    if (out.mode_changed) {
      log.Info("mode", {{"to", ModeName(out.mode)}, {"tick", out.tick}});
      heartbeat.SetState(LifecycleOf(out.mode));
      heartbeat.PublishNow();
    }
    const WbcCounters& c = core.counters();
    heartbeat.SetTick(out.tick);
    heartbeat.SetCounter(0, static_cast<int64_t>(core.mode()));
    heartbeat.SetCounter(1, static_cast<int64_t>(c.total_safety_trips()));
    heartbeat.SetCounter(2, static_cast<int64_t>(core.last_safety_cause()));
    heartbeat.SetCounter(3, static_cast<int64_t>(c.refused_requests));
    heartbeat.SetCounter(4, static_cast<int64_t>(c.plans_received));
    heartbeat.SetCounter(5, static_cast<int64_t>(c.late_plan_ticks));
    heartbeat.SetCounter(6, static_cast<int64_t>(c.torque_clamps));
    heartbeat.SetCounter(7, plan_wait_timeouts);
    heartbeat.RecordLoopTime(static_cast<double>(service::MonotonicNs() - start_ns - waited_ns) * 1e-3);
  }
  heartbeat.SetState(msg::Lifecycle::kStopping);
  heartbeat.PublishNow();
  log.Info("stopped", {{"ticks", core.counters().ticks}, {"safety_trips", core.counters().total_safety_trips()}});
  return 0;
}

}  // namespace
}  // namespace tvmpc::wbc_service

int main(int argc, char** argv) {
  CLI::App extra;
  bool lockstep = false;
  extra.add_flag("--lockstep", lockstep, "lockstep QoS and waits (simulation): LowCmd_ k for BodyState_ k");
  auto options = tvmpc::service::ParseOptions(argc, argv, "wbc", "Whole-body controller (KinWBC + WBIC)", &extra);
  if (options.exit_code) return *options.exit_code;
  try {
    const std::string path =
        options.config_path.empty() ? std::string(TVMPC_WBC_SOURCE_DIR) + "/configs/wbc.yaml" : options.config_path;
    const tvmpc::wbc_service::WbcConfig cfg = tvmpc::wbc_service::LoadWbcConfig(path, options.sets);
    if (options.check_config) return tvmpc::service::CheckedConfig(options, path);
    return tvmpc::wbc_service::Run(options, cfg, lockstep);
  } catch (const std::exception& e) {
    std::cerr << "wbc: error: " << e.what() << "\n";
    return 1;
  }
}
