// tvmpc_state_estimator: BodyState_ for every LowState_ (same tick), from the IMU and leg
// kinematics (EstimatorCore), with the contact belief from the newest MpcPlan_. Wiring only.
//
// No low_state yet: lifecycle inactive, nothing published. low_state silent for stale_timeout_s
// (wall time): one BodyState_ per stale period repeating the last tick with status stale_input,
// lifecycle degraded, counted (in lockstep only the lifecycle and the counter: see the loop). Diagnostics counters: 0 samples, 1 NaN samples rejected, 2 stale
// events, 3 filter failures. Exit: 0 on SIGINT/SIGTERM, 1 on a setup error, 2 on bad arguments.
#include <iostream>

#include "common/dds/dds.hpp"
#include "common/model/model_config.hpp"
#include "common/service/clock.hpp"
#include "common/service/heartbeat.hpp"
#include "common/service/options.hpp"
#include "common/service/shutdown_signal.hpp"
#include "services/state_estimator/estimator_config.hpp"
#include "services/state_estimator/estimator_core.hpp"
#include "services/state_estimator/msg_translation.hpp"

namespace tvmpc::estimator {
namespace {

int Run(const service::Options& options, bool lockstep) {
  const service::Logger log = service::MakeLogger(options);
  const EstimatorConfig cfg = LoadEstimatorConfig(options.config_path, options.sets);
  if (options.check_config) return service::CheckedConfig(options, options.config_path);
  const model::RobotModel robot = model::LoadRobotModel(cfg.robot_model);
  service::ShutdownSignal shutdown;

  dds::Participant participant(options.domain);
  dds::Topic<msg::LowState> low_topic(participant, msg::TopicName(options.robot, msg::topic::kLowState));
  dds::Topic<msg::MpcPlan> plan_topic(participant, msg::TopicName(options.robot, msg::topic::kMpcPlan));
  dds::Topic<msg::BodyState> body_topic(participant, msg::TopicName(options.robot, msg::topic::kBodyState));
  dds::Reader<msg::LowState> low_reader(participant, low_topic,
                                        dds::TopicQos(msg::topic::kLowState, lockstep, false));
  dds::Reader<msg::MpcPlan> plan_reader(participant, plan_topic,
                                        dds::TopicQos(msg::topic::kMpcPlan, lockstep, false));
  dds::Writer<msg::BodyState> body_writer(participant, body_topic,
                                          dds::TopicQos(msg::topic::kBodyState, lockstep, true));
  service::Heartbeat heartbeat(participant, options.robot, options.service_name, 0.5, cfg.tick_s * 1e6);
  heartbeat.SetState(msg::Lifecycle::kInactive);
  heartbeat.PublishNow();
  log.Info("started", {{"domain", options.domain}, {"lockstep", lockstep}, {"urdf", cfg.robot_model.urdf_file}});

  EstimatorCore core(robot, cfg);
  EstimatorInputs in;
  BodyEstimate estimate;
  msg::BodyState body_msg{};
  msg::MpcPlan plan_msg{};
  bool received_any = false;
  int64_t stale_events = 0;
  const auto stale_ns = static_cast<int64_t>(cfg.stale_timeout_s * 1e9);
  int64_t last_sample_ns = service::MonotonicNs();
  int64_t last_stale_report_ns = 0;
  const int64_t wait_ns = std::min<int64_t>(stale_ns, 100'000'000);

  while (!shutdown.requested()) {
    const bool data = low_reader.WaitForData(wait_ns);
    const int64_t now_ns = service::MonotonicNs();
    if (data) {
      if (plan_reader.TakeLatest(&plan_msg)) {
        TimingFromPlan(plan_msg, &in.plan_timing);
        in.plan_tick = plan_msg.tick;
        in.has_plan_timing = true;
      }
      low_reader.TakeEach([&](const msg::LowState& low) {
        const int64_t t0 = service::MonotonicNs();
        FromMsg(low, &in);
        core.Step(in, &estimate);
        ToMsg(estimate, &body_msg);
        body_writer.Write(body_msg);
        heartbeat.RecordLoopTime(static_cast<double>(service::MonotonicNs() - t0) * 1e-3);
        heartbeat.SetTick(low.tick);
      });
      if (!received_any || heartbeat.state() != msg::Lifecycle::kActive) {
        heartbeat.SetState(msg::Lifecycle::kActive);
        heartbeat.SetError("");
        heartbeat.PublishNow();
      }
      received_any = true;
      last_sample_ns = now_ns;
    } else if (received_any && now_ns - last_sample_ns > stale_ns && now_ns - last_stale_report_ns > stale_ns) {
      // In lockstep a silent low_state means the loop waits for a slow participant, not that data
      // is old: report it in diagnostics only, never re-publish a tick (consumers wait for k+1).
      if (!lockstep) {
        core.MarkStale(&estimate);
        ToMsg(estimate, &body_msg);
        body_writer.Write(body_msg);
      }
      ++stale_events;
      last_stale_report_ns = now_ns;
      if (heartbeat.state() != msg::Lifecycle::kDegraded) {
        heartbeat.SetState(msg::Lifecycle::kDegraded);
        heartbeat.SetError("low_state stale: no sample within stale_timeout_s");
        log.Warn("low_state stale", {{"last_tick", static_cast<unsigned long long>(estimate.tick)}});
        heartbeat.PublishNow();
      }
    }
    const EstimatorCounters& c = core.counters();
    heartbeat.SetCounter(0, c.samples);
    heartbeat.SetCounter(1, c.rejected_nan);
    heartbeat.SetCounter(2, stale_events);
    heartbeat.SetCounter(3, c.filter_failures);
    heartbeat.Update();
  }
  heartbeat.SetState(msg::Lifecycle::kStopping);
  heartbeat.PublishNow();
  log.Info("stopped", {{"samples", static_cast<long long>(core.counters().samples)}});
  return 0;
}

}  // namespace
}  // namespace tvmpc::estimator

int main(int argc, char** argv) {
  CLI::App extra;
  bool lockstep = false;
  extra.add_flag("--lockstep", lockstep, "Lockstep QoS (reliable, deep history): process every low_state tick");
  auto options = tvmpc::service::ParseOptions(
      argc, argv, "state_estimator",
      "State estimator: BodyState_ (pose, twist, feet, contact, terrain plane) for every LowState_", &extra);
  if (options.exit_code) return *options.exit_code;
  if (options.config_path.empty()) {
    std::cerr << "state_estimator: error: --config FILE is required (e.g. configs/state_estimator.yaml)\n";
    return 2;
  }
  try {
    return tvmpc::estimator::Run(options, lockstep);
  } catch (const std::exception& e) {
    std::cerr << "state_estimator: error: " << e.what() << "\n";
    return 1;
  }
}
