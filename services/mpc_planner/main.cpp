// tvmpc_mpc_planner: the body planner behind rt/<robot>/mpc_plan. Wiring only (config, DDS endpoints, loop); the
// logic is PlannerCore.
//
// Reads body_state (every sample in --lockstep, oldest first; the newest otherwise), high_cmd (every sample,
// folded by FoldCommand so that a re-send cannot erase a pending leap trigger) and terrain (newest);
// on each plan tick (multiples of mpc_period_ticks) publishes the MpcPlan_ computed for exactly that tick.
// No body_state yet: nothing is published. --dump-qp DIR writes the QP of every solve as DIR/qp_<tick>.json
// (allocates: for debugging, not for timing runs). SIGINT/SIGTERM: stop, exit 0. Setup errors: exit 1 with the
// message (config errors name the file and key).
#include <array>
#include <iostream>
#include <string>

#include "common/dds/dds.hpp"
#include "common/qp/problem_io.hpp"
#include "common/service/clock.hpp"
#include "common/service/heartbeat.hpp"
#include "common/service/options.hpp"
#include "common/service/shutdown_signal.hpp"
#include "services/mpc_planner/plan_messages.hpp"
#include "services/mpc_planner/planner_config.hpp"
#include "services/mpc_planner/planner_core.hpp"

namespace tvmpc::planner {
namespace {

constexpr int64_t kWaitNs = 100'000'000;  // wake at least every 100 ms for the heartbeat
constexpr size_t kBodyBatch = 64;         // lockstep: body_state samples taken per wake-up

struct Flags {
  bool lockstep = false;
  std::string dump_qp_dir;
};

int Run(const service::Options& options, const PlannerConfig& cfg, const Flags& flags) {
  const service::Logger log = service::MakeLogger(options);
  service::ShutdownSignal shutdown;

  dds::Participant participant(options.domain);
  dds::Topic<msg::BodyState> body_topic(participant, msg::TopicName(options.robot, msg::topic::kBodyState));
  dds::Topic<msg::HighCmd> cmd_topic(participant, msg::TopicName(options.robot, msg::topic::kHighCmd));
  dds::Topic<msg::Terrain> terrain_topic(participant, msg::TopicName(options.robot, msg::topic::kTerrain));
  dds::Topic<msg::MpcPlan> plan_topic(participant, msg::TopicName(options.robot, msg::topic::kMpcPlan));
  dds::Reader<msg::BodyState> body_reader(participant, body_topic,
                                          dds::TopicQos(msg::topic::kBodyState, flags.lockstep, false), kBodyBatch);
  dds::Reader<msg::HighCmd> cmd_reader(participant, cmd_topic, dds::TopicQos(msg::topic::kHighCmd, flags.lockstep, false));
  dds::Reader<msg::Terrain> terrain_reader(participant, terrain_topic,
                                           dds::TopicQos(msg::topic::kTerrain, flags.lockstep, false));
  dds::Writer<msg::MpcPlan> plan_writer(participant, plan_topic, dds::TopicQos(msg::topic::kMpcPlan, flags.lockstep, true));
  dds::WaitSet waitset(participant);
  waitset.Attach(body_reader, 0);
  service::Heartbeat heartbeat(participant, options.robot, options.service_name, 0.5, 1000.0 * cfg.late_solve_ms);
  heartbeat.SetState(msg::Lifecycle::kStarting);
  heartbeat.PublishNow();

  PlannerCore core(cfg);
  log.Info("started", {{"planner", core.planner_name()},
                       {"horizon", cfg.horizon},
                       {"dt_s", cfg.dt_s()},
                       {"period_ticks", cfg.mpc_period_ticks},
                       {"lockstep", flags.lockstep},
                       {"domain", options.domain},
                       {"dump_qp", flags.dump_qp_dir}});
  heartbeat.SetState(msg::Lifecycle::kInactive);

  Inputs in;
  Outputs out;
  std::array<msg::HighCmd, 8> cmds{};
  msg::Terrain terrain_msg{};
  msg::MpcPlan plan_msg{};
  std::array<msg::BodyState, kBodyBatch> bodies{};
  long long plans = 0, degraded = 0, leaps_rejected = 0;
  bool dumping = !flags.dump_qp_dir.empty();
  bool was_degraded = false;

  auto process = [&](const msg::BodyState& body) {
    const int64_t start_ns = service::MonotonicNs();
    in.tick = body.tick;
    in.body = FromMsg(body);
    core.Step(in, &out);
    if (out.leap_rejected) {
      ++leaps_rejected;
      log.Warn("leap rejected: lift-off before the gait's next phase boundary, or a leap in progress",
               {{"tick", static_cast<unsigned long long>(in.tick)}});
    }
    if (!out.plan_ready) return;
    ToMsg(out.plan, &plan_msg);
    if (!plan_writer.Write(plan_msg)) heartbeat.SetError("mpc_plan write failed");
    ++plans;
    if (out.plan.degraded) ++degraded;
    if (out.plan.degraded != was_degraded || plans == 1) {
      heartbeat.SetState(out.plan.degraded ? msg::Lifecycle::kDegraded : msg::Lifecycle::kActive);
      if (out.plan.degraded) {
        log.Warn("plan degraded (shifted previous plan)", {{"tick", static_cast<unsigned long long>(in.tick)},
                                                           {"status", out.plan.status}});
      }
      was_degraded = out.plan.degraded;
    }
    heartbeat.SetTick(in.tick);
    heartbeat.RecordLoopTime(static_cast<double>(service::MonotonicNs() - start_ns) * 1e-3);
    if (dumping && out.solved) {
      const std::string path = flags.dump_qp_dir + "/qp_" + std::to_string(in.tick) + ".json";
      try {
        core.WriteLastQpJson(path);
      } catch (const std::exception& e) {
        log.Error("--dump-qp disabled", {{"error", e.what()}});
        dumping = false;
      }
    }
  };

  while (!shutdown.requested()) {
    size_t tokens[2];
    waitset.Wait(kWaitNs, tokens, 2);
    for (size_t n = 0; (n = cmd_reader.TakeAll(cmds.data(), cmds.size())) > 0;) {
      for (size_t i = 0; i < n; ++i) FoldCommand(FromMsg(cmds[i]), &in.command);
      if (n < cmds.size()) break;
    }
    if (terrain_reader.TakeLatest(&terrain_msg)) in.terrain = FromMsg(terrain_msg, cfg.friction_mu);
    if (flags.lockstep) {
      size_t n = 0;
      while ((n = body_reader.TakeAll(bodies.data(), bodies.size())) > 0) {
        for (size_t i = 0; i < n; ++i) process(bodies[i]);
        if (n < bodies.size()) break;
      }
    } else if (body_reader.TakeLatest(&bodies[0])) {
      process(bodies[0]);
    }
    heartbeat.SetCounter(0, plans);
    heartbeat.SetCounter(1, degraded);
    heartbeat.SetCounter(2, core.solve_count());
    heartbeat.SetCounter(3, leaps_rejected);
    heartbeat.SetCounter(4, static_cast<int64_t>(out.plan.solve_time_us));
    heartbeat.Update();
  }
  heartbeat.SetState(msg::Lifecycle::kStopping);
  heartbeat.PublishNow();
  log.Info("stopped", {{"plans", plans}, {"degraded", degraded}, {"solves", core.solve_count()}});
  return 0;
}

}  // namespace
}  // namespace tvmpc::planner

int main(int argc, char** argv) {
  CLI::App extra;
  tvmpc::planner::Flags flags;
  extra.add_flag("--lockstep", flags.lockstep, "process every body_state sample in order (simulation lockstep)");
  extra.add_option("--dump-qp", flags.dump_qp_dir, "write the QP of every solve to DIR/qp_<tick>.json");
  auto options = tvmpc::service::ParseOptions(argc, argv, "mpc_planner",
                                              "Planner: gait schedule + time-varying MPC (or the convex-MPC baseline)",
                                              &extra);
  if (options.exit_code) return *options.exit_code;
  try {
    if (options.config_path.empty()) throw std::runtime_error("--config FILE is required (configs/mpc_planner.yaml)");
    const tvmpc::planner::PlannerConfig cfg = tvmpc::planner::LoadPlannerConfigFile(options.config_path, options.sets);
    if (options.check_config) return tvmpc::service::CheckedConfig(options, options.config_path);
    return tvmpc::planner::Run(options, cfg, flags);
  } catch (const std::exception& e) {
    std::cerr << "mpc_planner: error: " << e.what() << "\n";
    return 1;
  }
}
