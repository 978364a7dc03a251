// tvmpc_hw_bridge: the real Mini Cheetah (two SPIne boards + 3DM-GX5 IMU) behind
// rt/<robot>/low_state and rt/<robot>/low_cmd, with the same types and QoS as the simulator bridge,
// plus rt/<robot>/estop. Wiring only: config, devices, DDS endpoints and the fixed-rate loop; the
// logic is in HwBridgeCore.
//
// Loop per tick (cfg.rate_hz, absolute-time sleep on CLOCK_MONOTONIC):
//   Read joints (last exchange) and IMU -> take newest low_cmd, estop samples -> core.Step -> one
//   SPIne exchange with the safe commands -> publish low_state -> heartbeat.
// SIGINT/SIGTERM: damping for shutdown_damping_s, then motors off, exit 0. Setup errors: exit 1
// with the message. --dry-run: sensors only, the motors are never enabled.
#include <time.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>

#include "common/dds/dds.hpp"
#include "common/service/clock.hpp"
#include "common/service/heartbeat.hpp"
#include "common/service/options.hpp"
#include "common/service/shutdown_signal.hpp"
#include "services/hw_bridge/hw_bridge_config.hpp"
#include "services/hw_bridge/hw_bridge_core.hpp"
#include "services/hw_bridge/imu_device.hpp"
#include "services/hw_bridge/msg_translation.hpp"
#include "services/hw_bridge/spine_device.hpp"

namespace tvmpc::hw {
namespace {

msg::Lifecycle LifecycleOf(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::kDisabled:
      return msg::Lifecycle::kInactive;
    case SafetyMode::kEnabling:
    case SafetyMode::kActive:
      return msg::Lifecycle::kActive;
    case SafetyMode::kDamping:
      return msg::Lifecycle::kDegraded;
  }
  return msg::Lifecycle::kError;
}

const char* FaultText(uint32_t faults) {
  if (faults & fault::kEstop) return "estop engaged: damping";
  if (faults & fault::kShutdown) return "shutdown signal: damping";
  if (faults & fault::kBadChecksum) return "low_cmd rejected: bad checksum: damping";
  if (faults & fault::kInvalidCommand) return "low_cmd rejected: NaN/inf or out of range: damping";
  if (faults & fault::kCmdTimeout) return "low_cmd watchdog expired: damping";
  if (faults & fault::kSoftLimit) return "joint soft limit exceeded: damping";
  if (faults & fault::kMotorLink) return "SPIne link failing: damping";
  return "";
}

SpineDevice::TransportFactory MakeTransportFactory(const SpineConfig& spine) {
  return [spine](int board) -> std::unique_ptr<SpiTransport> {
    const std::string& path = spine.devices[static_cast<size_t>(board)];
    if (spine.transport == SpineTransportKind::kSpidev) {
      return std::make_unique<SpidevTransport>(path, static_cast<uint32_t>(spine.speed_hz));
    }
    constexpr int kEmulatorStartWaitMs = 5000;  // the emulator may start in parallel (compositions)
    return std::make_unique<SocketTransport>(
        SocketTransport::Connect(path, spine.emulator_timeout_ms, kEmulatorStartWaitMs));
  };
}

int Run(const service::Options& options, HwBridgeConfig cfg, bool dry_run_flag) {
  const service::Logger log = service::MakeLogger(options);
  if (dry_run_flag) cfg.dry_run = true;
  cfg.safety.dry_run = cfg.dry_run;
  service::ShutdownSignal shutdown;

  dds::Participant participant(options.domain);
  dds::Topic<msg::LowState> state_topic(participant,
                                        msg::TopicName(options.robot, msg::topic::kLowState));
  dds::Topic<msg::LowCmd> cmd_topic(participant,
                                    msg::TopicName(options.robot, msg::topic::kLowCmd));
  dds::Topic<msg::Estop> estop_topic(participant,
                                     msg::TopicName(options.robot, msg::topic::kEstop));
  dds::Writer<msg::LowState> state_writer(participant, state_topic,
                                          dds::TopicQos(msg::topic::kLowState, false, true));
  dds::Reader<msg::LowCmd> cmd_reader(participant, cmd_topic,
                                      dds::TopicQos(msg::topic::kLowCmd, false, false));
  dds::Reader<msg::Estop> estop_reader(participant, estop_topic,
                                       dds::TopicQos(msg::topic::kEstop, false, false));
  const double period_s = 1.0 / cfg.rate_hz;
  service::Heartbeat heartbeat(participant, options.robot, options.service_name, 0.5,
                               period_s * 1e6);
  heartbeat.SetState(msg::Lifecycle::kStarting);
  heartbeat.PublishNow();

  SpineDevice spine(cfg.conventions, MakeTransportFactory(cfg.spine));
  MicrostrainImu imu(cfg.imu);
  spine.Configure();
  imu.Configure();
  spine.Activate();
  imu.Activate();
  HwBridgeCore core(cfg.safety);
  log.Info("started",
           {{"transport",
             cfg.spine.transport == SpineTransportKind::kSpidev ? "spidev" : "emulator-socket"},
            {"spine0", cfg.spine.devices[0]},
            {"spine1", cfg.spine.devices[1]},
            {"imu", cfg.imu.device},
            {"rate_hz", cfg.rate_hz},
            {"dry_run", cfg.dry_run},
            {"domain", options.domain},
            {"enable_on_start", cfg.safety.enable_on_start}});

  HwBridgeInputs in;
  HwBridgeOutputs out;
  LowCommand command;
  msg::LowCmd cmd_msg{};
  msg::LowState state_msg{};
  bool estop_engaged = false;
  SafetyMode last_mode = SafetyMode::kDisabled;
  int64_t shutdown_started_ns = -1;
  const auto period_ns = static_cast<int64_t>(period_s * 1e9);
  int64_t next_ns = service::MonotonicNs();
  while (true) {
    next_ns += period_ns;
    timespec wake{static_cast<time_t>(next_ns / 1000000000),
                  static_cast<long>(next_ns % 1000000000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr);
    const int64_t start_ns = service::MonotonicNs();
    if (start_ns - next_ns >
        period_ns) {  // missed a whole tick: count it and do not try to catch up
      heartbeat.CountOverrun();
      next_ns = start_ns;
    }
    const double now_s = static_cast<double>(start_ns) * 1e-9;

    in.now_s = now_s;
    in.stamp_ns = static_cast<uint64_t>(service::WallNs());
    in.spine_status = spine.Read(&in.joints);
    const SpineCounters& sc = spine.counters();
    in.max_consecutive_link_failures =
        std::max(sc.consecutive_failures[0], sc.consecutive_failures[1]);
    in.imu_status = imu.Read(now_s, &in.imu);
    in.command = nullptr;
    if (cmd_reader.TakeLatest(&cmd_msg)) {
      command = FromMsg(cmd_msg);
      in.command = &command;
      in.command_received_s = now_s;
    }
    in.enable_request = false;
    estop_reader.TakeEach([&](const msg::Estop& e) {
      estop_engaged = e.engaged != 0;
      if (IsEnableRequest(e)) in.enable_request = true;
    });
    in.estop_engaged = estop_engaged;
    in.shutdown_request = shutdown.requested();
    core.Step(in, &out);
    spine.Write(out.commands);
    ToMsg(out.low_state, &state_msg);
    state_writer.Write(state_msg);

    if (out.new_faults != 0) heartbeat.SetError(FaultText(out.new_faults));
    if (out.mode != last_mode) {
      log.Info("safety mode", {{"from", SafetyModeName(last_mode)},
                               {"to", SafetyModeName(out.mode)},
                               {"faults", static_cast<unsigned>(out.faults)},
                               {"tick", out.low_state.tick}});
      if (in.enable_request && out.mode == SafetyMode::kEnabling) heartbeat.SetError("");
      last_mode = out.mode;
      heartbeat.SetState(LifecycleOf(out.mode));
    } else if (in.enable_request && out.mode != SafetyMode::kEnabling &&
               out.mode != SafetyMode::kActive) {
      log.Warn("enable refused", {{"mode", SafetyModeName(out.mode)},
                                  {"faults", static_cast<unsigned>(out.faults)},
                                  {"dry_run", cfg.dry_run}});
    }
    const SafetyCounters& safety = core.safety().counters();
    heartbeat.SetTick(out.low_state.tick);
    heartbeat.SetCounter(0, static_cast<int64_t>(safety.commands_accepted));
    heartbeat.SetCounter(1, static_cast<int64_t>(safety.commands_rejected));
    heartbeat.SetCounter(2, static_cast<int64_t>(safety.watchdog_trips));
    heartbeat.SetCounter(3, static_cast<int64_t>(sc.bad_checksums[0] + sc.bad_checksums[1]));
    heartbeat.SetCounter(4, static_cast<int64_t>(sc.transfer_errors[0] + sc.transfer_errors[1]));
    heartbeat.SetCounter(5, static_cast<int64_t>(imu.parser_counters().packets_ok));
    heartbeat.SetCounter(6, static_cast<int64_t>(imu.parser_counters().checksum_errors));
    heartbeat.SetCounter(7, static_cast<int64_t>(out.faults));
    heartbeat.RecordLoopTime(static_cast<double>(service::MonotonicNs() - start_ns) * 1e-3);
    heartbeat.Update();

    if (in.shutdown_request) {
      if (shutdown_started_ns < 0) {
        shutdown_started_ns = start_ns;
        heartbeat.SetState(msg::Lifecycle::kStopping);
        log.Info("shutdown requested: damping", {{"signal", shutdown.signal_number()}});
      }
      if (static_cast<double>(start_ns - shutdown_started_ns) * 1e-9 >= cfg.shutdown_damping_s)
        break;
    }
  }
  spine.Deactivate();  // one motors-off frame to each board
  imu.Deactivate();
  heartbeat.SetState(msg::Lifecycle::kStopping);
  heartbeat.PublishNow();
  log.Info("stopped",
           {{"ticks", core.tick()}, {"rejected", core.safety().counters().commands_rejected}});
  return 0;
}

}  // namespace
}  // namespace tvmpc::hw

int main(int argc, char** argv) {
  CLI::App extra;
  bool dry_run = false;
  extra.add_flag("--dry-run", dry_run,
                 "read the sensors and publish low_state; never enable the motors");
  auto options = tvmpc::service::ParseOptions(
      argc, argv, "hw_bridge", "Hardware bridge: SPIne boards + IMU behind low_state/low_cmd",
      &extra);
  if (options.exit_code) return *options.exit_code;
  try {
    if (options.config_path.empty())
      throw std::runtime_error("--config FILE is required (configs/hw_bridge.yaml)");
    const tvmpc::hw::HwBridgeConfig cfg = tvmpc::hw::LoadHwBridgeConfig(options.config_path, options.sets);
    if (options.check_config) return tvmpc::service::CheckedConfig(options, options.config_path);
    return tvmpc::hw::Run(options, cfg, dry_run);
  } catch (const std::exception& e) {
    std::cerr << "hw_bridge: error: " << e.what() << "\n";
    return 1;
  }
}
