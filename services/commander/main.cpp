// tvmpc_commander: plays a scenario (--scenario FILE) as HighCmd_ on rt/<robot>/high_cmd, timed by
// the trunk samples' clock (sim/ground_truth in simulation, body_state on hardware: never the
// wall clock), prints progress on stderr once a second, and at the end prints and writes the run
// summary JSON (--summary PATH). Without --scenario: interactive keyboard/joystick teleop
// (services/commander/teleop.hpp). Wiring only; the logic is CommanderCore.
//
// Exit status: 0 scenario succeeded (or interactive quit, or SIGINT/SIGTERM), 1 scenario failed
// (criteria not met, fall, stall) or setup error, 2 usage error.
#include <array>
#include <cstdio>
#include <iostream>
#include <string>

#include "common/dds/dds.hpp"
#include "common/service/clock.hpp"
#include "common/service/heartbeat.hpp"
#include "common/service/options.hpp"
#include "common/service/shutdown_signal.hpp"
#include "services/commander/commander_config.hpp"
#include "services/commander/commander_core.hpp"
#include "services/commander/commander_messages.hpp"
#include "services/commander/scenario.hpp"
#include "services/commander/summary_json.hpp"
#include "services/commander/teleop_devices.hpp"

namespace tvmpc::commander {
namespace {

constexpr int64_t kWaitNs = 50'000'000;  // wake at least every 50 ms (heartbeat, stall check)
constexpr size_t kBatch = 256;
constexpr double kLateHeartbeatS = 0.7;  // after the end: collect heartbeats for this long [s]

struct Flags {
  std::string scenario_path;
  std::string summary_path;
  bool lockstep = false;
};

double WallS() { return static_cast<double>(service::MonotonicNs()) * 1e-9; }

void PrintProgress(const Progress& p) {
  std::fprintf(stderr, "progress phase %d/%d %-14s t=%6.2f s  rtf %.2f  distance %.2f m  rms vel err %.3f m/s  falls %d\n",
               p.phase_index + 1, p.phase_count, p.phase_name.c_str(), p.scenario_time_s, p.real_time_factor,
               p.distance_m, p.rms_velocity_error_m_s, p.falls);
}

// Publishes HighCmd_ and the scenario's Terrain_ (both latched), and the scenario's pushes on sim_control.
struct CommandPort {
  CommandPort(const dds::Participant& participant, const std::string& robot, bool lockstep)
      : cmd_topic(participant, msg::TopicName(robot, msg::topic::kHighCmd)),
        terrain_topic(participant, msg::TopicName(robot, msg::topic::kTerrain)),
        control_topic(participant, msg::TopicName(robot, msg::topic::kSimControl)),
        cmd_writer(participant, cmd_topic, dds::TopicQos(msg::topic::kHighCmd, lockstep, true)),
        terrain_writer(participant, terrain_topic, dds::TopicQos(msg::topic::kTerrain, lockstep, true)),
        control_writer(participant, control_topic, dds::TopicQos(msg::topic::kSimControl, lockstep, true)) {}
  bool Send(const HighCommand& cmd) {
    ToMsg(cmd, static_cast<uint64_t>(service::WallNs()), &msg);
    return cmd_writer.Write(msg);
  }
  bool SendPush(const Push& push) {
    msg::SimControl c{};
    c.stamp_ns = static_cast<uint64_t>(service::WallNs());
    c.sequence = ++push_sequence;
    c.command = msg::ToU8(msg::SimCommand::kPush);
    for (int i = 0; i < 3; ++i) c.push_force[i] = push.force_W_n(i);
    c.duration_s = push.duration_s;
    return control_writer.Write(c);
  }
  dds::Topic<msg::HighCmd> cmd_topic;
  dds::Topic<msg::Terrain> terrain_topic;
  dds::Topic<msg::SimControl> control_topic;
  dds::Writer<msg::HighCmd> cmd_writer;
  dds::Writer<msg::Terrain> terrain_writer;
  dds::Writer<msg::SimControl> control_writer;
  msg::HighCmd msg{};
  uint64_t push_sequence = 0;
};

int RunScenario(const service::Options& options, const CommanderConfig& cfg, const Flags& flags) {
  const service::Logger log = service::MakeLogger(options);
  service::ShutdownSignal shutdown;
  Scenario scenario = LoadScenarioFile(flags.scenario_path);

  dds::Participant participant(options.domain);
  CommandPort port(participant, options.robot, flags.lockstep);
  // Best-effort deep readers: they match the bridge's writers in either time mode and never slow
  // a lockstep run down; a lost sample only thins the metrics.
  dds::QosSettings motion_qos = dds::TopicQos(msg::topic::kGroundTruth, false, false);
  motion_qos.history_depth = 1024;
  dds::Topic<msg::GroundTruth> truth_topic(participant, msg::TopicName(options.robot, msg::topic::kGroundTruth));
  dds::Topic<msg::BodyState> body_topic(participant, msg::TopicName(options.robot, msg::topic::kBodyState));
  dds::Topic<msg::MpcPlan> plan_topic(participant, msg::TopicName(options.robot, msg::topic::kMpcPlan));
  dds::Topic<msg::Diagnostics> diag_topic(participant, msg::TopicName(options.robot, msg::topic::kDiagnostics));
  const bool use_truth = cfg.motion_source == MotionSource::kGroundTruth;
  std::optional<dds::Reader<msg::GroundTruth>> truth_reader;
  std::optional<dds::Reader<msg::BodyState>> body_reader;
  if (use_truth) {
    truth_reader.emplace(participant, truth_topic, motion_qos, kBatch);
  } else {
    body_reader.emplace(participant, body_topic, motion_qos, kBatch);
  }
  dds::QosSettings plan_qos = dds::TopicQos(msg::topic::kMpcPlan, false, false);
  plan_qos.history_depth = 64;
  dds::Reader<msg::MpcPlan> plan_reader(participant, plan_topic, plan_qos, 8);
  dds::Reader<msg::Diagnostics> diag_reader(participant, diag_topic,
                                            dds::TopicQos(msg::topic::kDiagnostics, false, false));
  dds::WaitSet waitset(participant);
  if (truth_reader) waitset.Attach(*truth_reader, 0);
  if (body_reader) waitset.Attach(*body_reader, 0);
  service::Heartbeat heartbeat(participant, options.robot, options.service_name);
  heartbeat.SetState(msg::Lifecycle::kInactive);
  heartbeat.PublishNow();

  log.Info("scenario loaded", {{"scenario", scenario.name},
                               {"file", flags.scenario_path},
                               {"phases", static_cast<long long>(scenario.phases.size())},
                               {"duration_s", scenario.total_duration_s()},
                               {"motion_source", use_truth ? "ground_truth" : "body_state"}});
  if (scenario.terrain) {
    msg::Terrain terrain{};
    ToMsg(*scenario.terrain, static_cast<uint64_t>(service::WallNs()), &terrain);
    port.terrain_writer.Write(terrain);
  }

  CommanderCore core(std::move(scenario), cfg.settings);
  CommanderOutputs out;
  long long sent = 0, motion_samples = 0;
  uint64_t last_tick = 0;
  auto handle = [&](const CommanderInputs& in) {
    core.Step(in, &out);
    if (out.send) {
      if (!port.Send(out.command)) heartbeat.SetError("high_cmd write failed");
      ++sent;
    }
    if (out.phase_changed) {
      const Phase& p = core.scenario().phases[static_cast<size_t>(out.progress.phase_index)];
      log.Info("phase", {{"index", out.progress.phase_index + 1},
                         {"name", p.name},
                         {"mode", Name(p.mode)},
                         {"gait", Name(p.gait)},
                         {"t_s", out.progress.scenario_time_s}});
      heartbeat.SetState(msg::Lifecycle::kActive);
    }
    if (out.push) {
      if (!port.SendPush(out.push_spec)) heartbeat.SetError("sim_control push write failed");
      log.Info("push", {{"force_x_n", out.push_spec.force_W_n.x()},
                        {"force_y_n", out.push_spec.force_W_n.y()},
                        {"force_z_n", out.push_spec.force_W_n.z()},
                        {"duration_s", out.push_spec.duration_s},
                        {"t_s", out.progress.scenario_time_s}});
    }
    if (out.progress_due) PrintProgress(out.progress);
  };

  std::array<msg::GroundTruth, kBatch> truths{};
  std::array<msg::BodyState, kBatch> bodies{};
  msg::MpcPlan plan{};
  msg::Diagnostics diag{};
  while (!shutdown.requested() && !core.finished()) {
    size_t tokens[1];
    waitset.Wait(kWaitNs, tokens, 1);
    const double now = WallS();
    CommanderInputs in;
    in.wall_time_s = now;
    size_t n = 0;
    while (!core.finished() && (n = truth_reader ? truth_reader->TakeAll(truths.data(), kBatch)
                                                 : body_reader->TakeAll(bodies.data(), kBatch)) > 0) {
      for (size_t i = 0; i < n && !core.finished(); ++i) {
        const MotionSample sample = truth_reader ? FromGroundTruth(truths[i]) : FromBodyState(bodies[i]);
        last_tick = truth_reader ? truths[i].tick : bodies[i].tick;
        in.motion = &sample;
        handle(in);
        ++motion_samples;
      }
      if (n < kBatch) break;
    }
    in.motion = nullptr;
    while (plan_reader.TakeAll(&plan, 1) == 1) {
      const PlanStatsSample stats = FromPlan(plan);
      in.plan = &stats;
      handle(in);
    }
    in.plan = nullptr;
    while (diag_reader.TakeAll(&diag, 1) == 1) {
      const DiagnosticsSample d = FromDiagnostics(diag);
      in.diagnostics = &d;
      handle(in);
    }
    in.diagnostics = nullptr;
    handle(in);
    heartbeat.SetTick(last_tick);
    heartbeat.SetCounter(0, sent);
    heartbeat.SetCounter(1, out.progress.phase_index);
    heartbeat.SetCounter(2, motion_samples);
    heartbeat.SetCounter(3, out.progress.falls);
    heartbeat.Update();
  }
  if (!core.finished()) core.Abort(WallS(), "stopped by signal " + std::to_string(shutdown.signal_number()));
  // The services' heartbeats (2 Hz) still in flight, e.g. the WBC's safety-trip counter.
  for (const double until = WallS() + kLateHeartbeatS; !shutdown.requested() && WallS() < until;) {
    shutdown.SleepFor(0.05);
    CommanderInputs in;
    in.wall_time_s = WallS();
    while (diag_reader.TakeAll(&diag, 1) == 1) {
      const DiagnosticsSample d = FromDiagnostics(diag);
      in.diagnostics = &d;
      core.Step(in, &out);
    }
    while (plan_reader.TakeAll(&plan, 1) == 1) {}  // plans after the end are not part of the run
    heartbeat.Update();
  }

  const RunSummary& summary = core.summary();
  const nlohmann::ordered_json json = SummaryToJson(summary, flags.scenario_path);
  std::cout << json.dump(2) << std::endl;
  if (!flags.summary_path.empty()) WriteSummaryFile(json, flags.summary_path);
  std::fprintf(stderr, "scenario %s: %s (%s), %.2f s simulated in %.2f s (rtf %.2f), distance %.2f m, falls %d%s%s\n",
               summary.scenario.c_str(), summary.success ? "SUCCESS" : "FAILED", summary.end_reason.c_str(),
               summary.simulated_s, summary.wall_s, summary.real_time_factor, summary.distance_m, summary.falls,
               flags.summary_path.empty() ? "" : ", summary ", flags.summary_path.c_str());
  for (const CriterionResult& c : summary.criteria) {
    if (!c.passed) std::fprintf(stderr, "  criterion %s = %.4g, wanted %s\n", c.name.c_str(), c.value, c.limit.c_str());
  }
  heartbeat.SetState(msg::Lifecycle::kStopping);
  heartbeat.PublishNow();
  port.cmd_writer.WaitForAcks(200'000'000);
  if (shutdown.requested()) return 0;
  return summary.success ? 0 : 1;
}

int RunInteractive(const service::Options& options, const CommanderConfig& cfg, const Flags& flags) {
  const service::Logger log = service::MakeLogger(options);
  service::ShutdownSignal shutdown;
  dds::Participant participant(options.domain);
  CommandPort port(participant, options.robot, flags.lockstep);
  service::Heartbeat heartbeat(participant, options.robot, options.service_name);
  heartbeat.SetState(msg::Lifecycle::kActive);
  heartbeat.PublishNow();
  RawTerminal terminal;
  Joystick joystick(cfg.teleop.joystick_device);
  log.Info("interactive", {{"keyboard", terminal.ok()}, {"joystick", joystick.ok() ? cfg.teleop.joystick_device : ""}});
  std::fprintf(stderr,
               "keys: space stand up/stop, w/s a/d velocity, q/e yaw, 0-6 gaits, l lie down, x damping, p passive, z quit\n");
  if (!terminal.ok() && !joystick.ok()) {
    log.Warn("no terminal on stdin and no joystick: sending the passive command only");
  }
  HighCommand cmd;
  uint64_t sequence = 0;
  double last_send = -1e9;
  bool quit = false;
  while (!shutdown.requested() && !quit) {
    bool changed = false;
    if (const auto key = terminal.ReadKey(20)) {
      const InputResult r = ApplyKey(*key, cfg.teleop, &cmd);
      quit = r == InputResult::kQuit;
      changed = r == InputResult::kChanged;
    } else if (!terminal.ok()) {
      shutdown.SleepFor(0.02);
    }
    while (const auto event = joystick.Read()) changed = ApplyJoystick(*event, cfg.teleop, &cmd) == InputResult::kChanged || changed;
    const double now = WallS();
    if (changed || now - last_send >= cfg.teleop.resend_period_s) {
      cmd.sequence = ++sequence;
      port.Send(cmd);
      last_send = now;
      if (changed) {
        std::fprintf(stderr, "command %s %s v=(%.2f, %.2f) m/s yaw rate %.2f rad/s\n", Name(cmd.mode),
                     Name(cmd.gait), cmd.velocity_body_m_s.x(), cmd.velocity_body_m_s.y(), cmd.yaw_rate_rad_s);
      }
    }
    heartbeat.SetCounter(0, static_cast<int64_t>(sequence));
    heartbeat.Update();
  }
  heartbeat.SetState(msg::Lifecycle::kStopping);
  heartbeat.PublishNow();
  return 0;
}

}  // namespace
}  // namespace tvmpc::commander

int main(int argc, char** argv) {
  CLI::App extra;
  tvmpc::commander::Flags flags;
  extra.add_option("--scenario", flags.scenario_path, "scenario timeline (configs/scenarios/*.yaml); none = interactive")
      ->check(CLI::ExistingFile)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // the launcher's --scenario overrides a default
  extra.add_option("--summary", flags.summary_path, "write the run summary JSON here at the scenario end")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  extra.add_flag("--lockstep", flags.lockstep, "lockstep run (QoS of the lockstep profile)");
  auto options = tvmpc::service::ParseOptions(argc, argv, "commander",
                                              "Commander: scenario timeline or keyboard/joystick -> HighCmd_", &extra);
  if (options.exit_code) return *options.exit_code;
  try {
    if (options.config_path.empty()) throw std::runtime_error("--config FILE is required (configs/commander.yaml)");
    const auto cfg = tvmpc::commander::LoadCommanderConfigFile(options.config_path, options.sets);
    if (options.check_config) {
      if (!flags.scenario_path.empty()) tvmpc::commander::LoadScenarioFile(flags.scenario_path);
      return tvmpc::service::CheckedConfig(
          options, options.config_path + (flags.scenario_path.empty() ? "" : ", scenario " + flags.scenario_path));
    }
    if (flags.scenario_path.empty()) return tvmpc::commander::RunInteractive(options, cfg, flags);
    return tvmpc::commander::RunScenario(options, cfg, flags);
  } catch (const std::exception& e) {
    std::cerr << "commander: error: " << e.what() << "\n";
    return 1;
  }
}
