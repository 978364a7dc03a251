// tvmpc_sim_bridge: the simulated Mini Cheetah on the DDS bus. To every other process it looks like the
// hardware bridge: it publishes low_state every tick and reads low_cmd; in addition it publishes
// sim/ground_truth every tick and obeys sim_control (reset, pause, resume, push).
//
// Time modes (config time.mode, or --lockstep / --realtime):
//  realtime: ticks paced by the wall clock (absolute deadlines); the newest valid low_cmd is used.
//  lockstep: publish low_state(k), wait for low_cmd with tick k, then advance to k+1. Before tick 0 the
//    bridge waits (without timeout) until a low_cmd writer is matched; then each tick waits at most
//    time.lockstep_timeout_s: on timeout it logs which tick and topic it waited for and exits with status 3
//    (on_lockstep_timeout: exit) or carries on with the motors damped (on_lockstep_timeout: damping).
// Published ticks keep increasing across resets; stamp_ns = published tick * tick period (sim time).
// Heartbeat counters: 0 accepted low_cmd, 1 rejected (invalid values), 2 bad checksum, 3 ignored
// (lockstep: wrong tick), 4 integrator failures, 5 sim_control commands, 6 lockstep timeouts, 7 missed ticks
// (realtime, from the first low_cmd on: stepped without a low_cmd answering that tick's low_state by its deadline).
// Exit status: 0 after SIGINT/SIGTERM, 1 setup error, 3 lockstep timeout, 4 integrator failure.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <CLI/CLI.hpp>

#include "common/dds/dds.hpp"
#include "common/service/clock.hpp"
#include "common/service/heartbeat.hpp"
#include "common/service/log.hpp"
#include "common/service/options.hpp"
#include "common/service/shutdown_signal.hpp"
#include "sim_bridge/integrator_factory.hpp"
#include "sim_bridge/msg_conversion.hpp"
#include "sim_bridge/sim_core.hpp"

namespace {

using namespace tvmpc;  // NOLINT: executable-local convenience
using sim::SimCore;

constexpr int kExitSetup = 1;
constexpr int kExitLockstepTimeout = 3;
constexpr int kExitIntegrator = 4;

void SleepUntil(int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = deadline_ns / 1'000'000'000;
  ts.tv_nsec = deadline_ns % 1'000'000'000;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// Everything the loop owns: the core, endpoints, heartbeat and bookkeeping.
class Bridge {
 public:
  Bridge(SimCore* sim, const service::Options& options, bool lockstep, const service::Logger& log)
      : sim_(*sim),
        log_(log),
        lockstep_(lockstep),
        tick_ns_(static_cast<int64_t>(sim->config().time.tick_s * 1e9 + 0.5)),
        participant_(options.domain),
        low_state_topic_(participant_, msg::TopicName(options.robot, msg::topic::kLowState)),
        low_cmd_topic_(participant_, msg::TopicName(options.robot, msg::topic::kLowCmd)),
        truth_topic_(participant_, msg::TopicName(options.robot, msg::topic::kGroundTruth)),
        control_topic_(participant_, msg::TopicName(options.robot, msg::topic::kSimControl)),
        low_state_writer_(participant_, low_state_topic_, dds::TopicQos(msg::topic::kLowState, lockstep, true)),
        truth_writer_(participant_, truth_topic_, dds::TopicQos(msg::topic::kGroundTruth, lockstep, true)),
        low_cmd_reader_(participant_, low_cmd_topic_, dds::TopicQos(msg::topic::kLowCmd, lockstep, false), 64),
        control_reader_(participant_, control_topic_, dds::TopicQos(msg::topic::kSimControl, lockstep, false)),
        heartbeat_(participant_, options.robot, options.service_name, 0.5,
                   static_cast<double>(tick_ns_) / 1e3) {}

  int Run(const service::ShutdownSignal& shutdown) {
    heartbeat_.SetState(msg::Lifecycle::kActive);
    heartbeat_.PublishNow();
    log_.Info("running", {{"mode", lockstep_ ? "lockstep" : "realtime"},
                          {"tick_s", sim_.config().time.tick_s},
                          {"integrator", sim::IntegratorMethodName(sim_.config().integrator.method)},
                          {"fixed_step_s", sim_.config().integrator.fixed_step_s},
                          {"terrain", sim_.terrain().name},
                          {"low_state", low_state_topic_.name()}});
    return lockstep_ ? RunLockstep(shutdown) : RunRealtime(shutdown);
  }

 private:
  uint64_t PublishedTick() const { return tick_base_ + sim_.tick(); }

  void Publish() {
    sim_.Sense(&low_state_);
    sim_.GetGroundTruth(&truth_);
    const uint64_t tick = PublishedTick();
    const uint64_t stamp = tick * static_cast<uint64_t>(tick_ns_);
    uint32_t flags = msg::kLowStateSimulated;
    if (lockstep_) flags |= msg::kLowStateLockstep;
    if (low_state_.damping_mode) flags |= msg::kLowStateCmdTimeout;
    if (last_bad_checksum_) flags |= msg::kLowStateCmdBadChecksum;
    if (paused_) flags |= msg::kLowStatePaused;
    sim::ToMsg(low_state_, tick, stamp, flags, &low_state_msg_);
    sim::ToMsg(truth_, tick, stamp, &truth_msg_);
    low_state_writer_.Write(low_state_msg_);
    truth_writer_.Write(truth_msg_);
    heartbeat_.SetTick(tick);
  }

  // Returns true if the command was accepted by the core.
  bool HandleCommand(const msg::LowCmd& cmd) {
    if (!msg::VerifyChecksum(cmd)) {
      ++bad_checksum_;
      last_bad_checksum_ = true;
      return false;
    }
    last_bad_checksum_ = false;
    sim::FromMsg(cmd, &cmd_input_);
    return sim_.SubmitCommand(cmd_input_) == sim::CommandCheck::kOk;
  }

  // Applies pending sim_control commands; true if the physics was reset.
  bool HandleControl() {
    bool reset = false;
    control_reader_.TakeEach([this, &reset](const msg::SimControl& c) {
      ++controls_;
      msg::SimCommand command = msg::SimCommand::kNone;
      if (!msg::FromU8(c.command, &command)) return;
      switch (command) {
        case msg::SimCommand::kNone:
          break;
        case msg::SimCommand::kPause:
          paused_ = true;
          break;
        case msg::SimCommand::kResume:
          paused_ = false;
          break;
        case msg::SimCommand::kPush:
          sim_.Push(Eigen::Vector3d(c.push_force[0], c.push_force[1], c.push_force[2]), c.duration_s);
          break;
        case msg::SimCommand::kResetToPose: {
          Eigen::Matrix<double, sim::kNumJoints, 1> q;
          for (int j = 0; j < sim::kNumJoints; ++j) q[j] = c.pose.q[j];
          const uint64_t before = PublishedTick();
          if (sim_.ResetToPose(Eigen::Vector3d(c.pose.position[0], c.pose.position[1], c.pose.position[2]),
                               Eigen::Quaterniond(c.pose.quaternion[0], c.pose.quaternion[1],
                                                  c.pose.quaternion[2], c.pose.quaternion[3]),
                               q)) {
            tick_base_ = before;
            reset = true;
            log_.Info("reset to pose", {{"tick", static_cast<unsigned long long>(before)}});
          }
          break;
        }
      }
    });
    return reset;
  }

  void UpdateHeartbeat() {
    const sim::CommandCounters& n = sim_.counters();
    heartbeat_.SetCounter(0, static_cast<int64_t>(n.accepted));
    heartbeat_.SetCounter(1, static_cast<int64_t>(n.rejected()));
    heartbeat_.SetCounter(2, bad_checksum_);
    heartbeat_.SetCounter(3, ignored_);
    heartbeat_.SetCounter(4, sim_.integrator_stats().failures);
    heartbeat_.SetCounter(5, controls_);
    heartbeat_.SetCounter(6, lockstep_timeouts_);
    heartbeat_.SetCounter(7, missed_ticks_);
    heartbeat_.Update();
  }

  // Advances one tick unless paused; false on an integrator failure (already reported).
  bool Advance() {
    if (paused_) return true;
    if (sim_.Step() == sim::StepStatus::kOk) return true;
    const std::string text = "integrator failed advancing to tick " + std::to_string(PublishedTick() + 1);
    log_.Error(text);
    heartbeat_.SetError(text);
    heartbeat_.SetState(msg::Lifecycle::kError);
    heartbeat_.PublishNow();
    return false;
  }

  int RunRealtime(const service::ShutdownSignal& shutdown) {
    int64_t deadline = service::MonotonicNs();
    while (!shutdown.requested()) {
      const int64_t start = service::MonotonicNs();
      HandleControl();
      Publish();
      const uint64_t k = PublishedTick();
      UpdateHeartbeat();
      deadline += tick_ns_;
      const int64_t now = service::MonotonicNs();
      heartbeat_.RecordLoopTime(static_cast<double>(now - start) / 1e3);
      if (now > deadline) {
        heartbeat_.CountOverrun();
        if (now - deadline > 10 * tick_ns_) deadline = now;  // far behind: do not try to catch up
      } else {
        SleepUntil(deadline);
      }
      // A tick whose own low_state has no answer by its deadline (none at all, or only an older tick's)
      // is a missed tick: the motors keep the previous command for it, as the real drivers would.
      const bool took = low_cmd_reader_.TakeLatest(&cmd_msg_);
      if (took) HandleCommand(cmd_msg_);
      if (commanded_ && (!took || cmd_msg_.tick != k)) ++missed_ticks_;
      commanded_ = commanded_ || took;  // counted from the controller's first command on
      if (!Advance()) return kExitIntegrator;
    }
    return 0;
  }

  int RunLockstep(const service::ShutdownSignal& shutdown) {
    const sim::SimConfig& cfg = sim_.config();
    // Tick 0 waits for a controller to exist at all (process start-up), then the per-tick timeout applies.
    while (!shutdown.requested() && low_cmd_reader_.matched_writers() == 0) {
      Publish();
      UpdateHeartbeat();
      shutdown.SleepFor(0.05);
    }
    const int64_t timeout_ns = static_cast<int64_t>(cfg.time.lockstep_timeout_s * 1e9);
    constexpr int64_t kRepublishNs = 100'000'000;  // low_state(k) again while waiting (discovery races)
    while (!shutdown.requested()) {
      const int64_t start = service::MonotonicNs();
      HandleControl();
      Publish();
      const uint64_t k = PublishedTick();
      bool answered = answered_tick_ == k;  // answered before a pause/resume interrupted the wait
      bool interrupted = false;  // reset, pause or resume while waiting: publish tick k again
      int64_t last_publish = start;
      while (!answered && !shutdown.requested()) {
        const int64_t now = service::MonotonicNs();
        if (now - start > timeout_ns) break;
        if (now - last_publish > kRepublishNs) {
          low_state_writer_.Write(low_state_msg_);
          truth_writer_.Write(truth_msg_);
          last_publish = now;
        }
        UpdateHeartbeat();
        low_cmd_reader_.WaitForData(std::min<int64_t>(20'000'000, timeout_ns));
        low_cmd_reader_.TakeEach([&](const msg::LowCmd& cmd) {
          if (answered || cmd.tick != k) {
            ++ignored_;
            log_.Debug("ignored low_cmd", {{"cmd_tick", static_cast<unsigned long long>(cmd.tick)},
                                           {"waiting_for", static_cast<unsigned long long>(k)}});
            return;
          }
          HandleCommand(cmd);  // an invalid command still answers the tick (motors keep the last command)
          answered = true;
          answered_tick_ = k;
        });
        const bool was_paused = paused_;
        // A reset publishes tick k again from the new state; an answer already taken still counts.
        if (HandleControl() || was_paused || paused_) interrupted = true;
        if (interrupted) break;
      }
      if (shutdown.requested()) break;
      if (paused_ || (interrupted && !answered)) {
        if (paused_) shutdown.SleepFor(0.1);  // paused: re-publish the frozen tick at 10 Hz
        continue;
      }
      if (!answered) {
        ++lockstep_timeouts_;
        const std::string text = "lockstep: no low_cmd with tick " + std::to_string(k) + " on " +
                                 low_cmd_topic_.name() + " within " + std::to_string(cfg.time.lockstep_timeout_s) +
                                 " s";
        heartbeat_.SetError(text);
        if (cfg.time.on_lockstep_timeout == sim::LockstepTimeoutAction::kExit) {
          log_.Error(text, {{"tick", static_cast<unsigned long long>(k)}});
          heartbeat_.SetState(msg::Lifecycle::kError);
          heartbeat_.PublishNow();
          return kExitLockstepTimeout;
        }
        log_.Warn(text + "; continuing with the last command (damping after command_timeout_s)");
        heartbeat_.SetState(msg::Lifecycle::kDegraded);
      }
      heartbeat_.RecordLoopTime(static_cast<double>(service::MonotonicNs() - start) / 1e3);
      answered_tick_ = kNoTick;
      if (!Advance()) return kExitIntegrator;
    }
    return 0;
  }

  static constexpr uint64_t kNoTick = ~uint64_t{0};

  SimCore& sim_;
  const service::Logger& log_;
  bool lockstep_;
  int64_t tick_ns_;
  dds::Participant participant_;
  dds::Topic<msg::LowState> low_state_topic_;
  dds::Topic<msg::LowCmd> low_cmd_topic_;
  dds::Topic<msg::GroundTruth> truth_topic_;
  dds::Topic<msg::SimControl> control_topic_;
  dds::Writer<msg::LowState> low_state_writer_;
  dds::Writer<msg::GroundTruth> truth_writer_;
  dds::Reader<msg::LowCmd> low_cmd_reader_;
  dds::Reader<msg::SimControl> control_reader_;
  service::Heartbeat heartbeat_;
  sim::LowStateOutput low_state_;
  sim::GroundTruthOutput truth_;
  sim::LowCmdInput cmd_input_;
  msg::LowState low_state_msg_{};
  msg::GroundTruth truth_msg_{};
  msg::LowCmd cmd_msg_{};
  uint64_t tick_base_ = 0;
  uint64_t answered_tick_ = kNoTick;  // lockstep: tick whose low_cmd was already taken
  int64_t missed_ticks_ = 0;          // realtime: ticks stepped without a low_cmd answering their low_state
  bool commanded_ = false;            // realtime: a low_cmd has arrived (missed ticks count from then)
  bool paused_ = false;
  bool last_bad_checksum_ = false;
  int64_t bad_checksum_ = 0, ignored_ = 0, controls_ = 0, lockstep_timeouts_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App extra;
  std::string terrain_file, initial;
  bool lockstep = false, realtime = false;
  extra.add_option("--terrain", terrain_file, "terrain YAML (configs/terrain/*.yaml); overrides terrain_file");
  extra.add_option("--initial", initial, "initial pose: folded | standing; overrides initial.pose")
      ->check(CLI::IsMember({"folded", "standing"}));
  std::string integrator;
  extra.add_option("--integrator", integrator,
                   "METHOD[:FIXED_STEP_S[:ACCURACY[:implicit|explicit]]], e.g. cpodes or "
                   "semi_explicit_euler:1e-4::explicit; overrides integrator.method / fixed_step_s / accuracy / "
                   "implicit_contact_damping");
  CLI::Option* lock_flag = extra.add_flag("--lockstep", lockstep, "lockstep time (overrides time.mode)");
  extra.add_flag("--realtime", realtime, "wall-clock time (overrides time.mode)")->excludes(lock_flag);
  service::Options options = service::ParseOptions(
      argc, argv, "sim_bridge", "Simbody simulation of the Mini Cheetah publishing low_state like the hardware",
      &extra);
  if (options.exit_code) return *options.exit_code;
  const service::Logger log = service::MakeLogger(options);
  try {
    const std::string config_path =
        options.config_path.empty() ? std::string(TVMPC_SOURCE_DIR) + "/configs/sim_bridge.yaml" : options.config_path;
    sim::SimConfig cfg = sim::LoadSimConfig(config_path, options.sets);
    if (!terrain_file.empty()) cfg.terrain_file = terrain_file;
    if (initial == "folded") cfg.initial.pose = sim::InitialPose::kFolded;
    if (initial == "standing") cfg.initial.pose = sim::InitialPose::kStanding;
    if (!integrator.empty()) {
      std::string problem;
      if (!sim::ParseIntegratorSpec(integrator, cfg.time.tick_s, &cfg.integrator, &problem)) {
        log.Error("setup failed", {{"error", "--integrator " + problem}});
        return kExitSetup;
      }
    }
    if (lockstep) cfg.time.mode = sim::TimeMode::kLockstep;
    if (realtime) cfg.time.mode = sim::TimeMode::kRealtime;
    const sim::Terrain terrain = sim::LoadTerrain(cfg.terrain_file);
    if (options.check_config) return service::CheckedConfig(options, config_path + ", terrain " + cfg.terrain_file);
    SimCore core(cfg, terrain);
    service::ShutdownSignal shutdown;
    Bridge bridge(&core, options, cfg.time.mode == sim::TimeMode::kLockstep, log);
    return bridge.Run(shutdown);
  } catch (const std::exception& e) {
    log.Error("setup failed", {{"error", e.what()}});
    return kExitSetup;
  }
}
