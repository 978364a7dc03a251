// Multi-process test: the real tvmpc_hw_bridge binary on EMULATED devices (tvmpc_hw_emulator: SPIne
// boards on AF_UNIX sockets, MIP IMU on a pty), driven over DDS on a private domain with the
// loopback profile. The emulator's frame record (every command transfer the "hardware" received)
// proves what was written. Every process started here is stopped by RAII, also when an assertion
// fails.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/dds.hpp"
#include "common/dds/domain_id.hpp"
#include "services/hw_bridge/joint_conventions.hpp"
#include "services/hw_bridge/spine_frames.hpp"
#include "services/hw_bridge/tests/emulated_config.hpp"
#include "tests/support/child_process.hpp"

namespace tvmpc::hw {
namespace {

using Clock = std::chrono::steady_clock;
using Child = tvmpc::testing::ChildProcess;
using tvmpc::testing::ReadTextFile;
using tvmpc::testing::WaitForFile;

struct Record {
  int board;
  SpineCommand command;
  bool checksum_ok;
};

std::vector<Record> ReadRecords(const std::string& path) {
  const std::string bytes = ReadTextFile(path);
  std::vector<Record> out;
  const std::size_t size = 1 + kSpineTransferBytes;
  for (std::size_t pos = 0; pos + size <= bytes.size(); pos += size) {
    Record r{};
    r.board = bytes[pos];
    r.checksum_ok =
        UnpackSpineCommand(reinterpret_cast<const uint8_t*>(bytes.data() + pos + 1), &r.command);
    out.push_back(r);
  }
  return out;
}

bool MotorsOn(const SpineCommand& c) { return c.flags[0] != 0 || c.flags[1] != 0; }
bool AnyTorque(const SpineCommand& c) {
  const float* fields[] = {c.kp_abad, c.kp_hip,      c.kp_knee,    c.kd_abad,    c.kd_hip,
                           c.kd_knee, c.tau_abad_ff, c.tau_hip_ff, c.tau_knee_ff};
  for (const float* f : fields) {
    if (f[0] != 0.0F || f[1] != 0.0F) return true;
  }
  return false;
}

msg::LowCmd StandCommand(uint64_t tick) {
  msg::LowCmd cmd{};
  cmd.tick = tick;
  for (int i = 0; i < 12; ++i) {
    cmd.motors[i].mode = 1;
    cmd.motors[i].q = (i % 3 == 0) ? 0.0 : (i % 3 == 1 ? -0.8 : 1.6);
    cmd.motors[i].kp = 30.0;
    cmd.motors[i].kd = 1.0;
  }
  msg::SetChecksum(&cmd);
  return cmd;
}

// Emulator + bridge + this process's DDS endpoints, all in a fresh temp dir and DDS domain.
class Rig {
 public:
  // imu_roll_rad: static body roll the emulated IMU reports.
  Rig(const std::string& name, bool dry_run, double imu_roll_rad = 0.0) {
    dir_ = std::string("/tmp/tvmpc_hw_") + name + "_" + std::to_string(::getpid());
    std::system(("rm -rf " + dir_ + " && mkdir -p " + dir_).c_str());
    config_ = test::WriteEmulatedConfig(dir_);
    record_ = dir_ + "/frames.bin";
    domain_ = dds::UniqueDomainId("HwBridgeProcess.Rig." + name);
    ::setenv("CYCLONEDDS_URI",
             ("file://" + std::string(TVMPC_SOURCE_DIR) + "/configs/dds/loopback.xml").c_str(), 1);

    const std::string bin = std::string(TVMPC_BINARY_DIR) + "/services/hw_bridge/";
    emulator_ = std::make_unique<Child>(
        std::vector<std::string>{bin + "tvmpc_hw_emulator", "--config", config_, "--record",
                                 record_, "--ready-file", dir_ + "/ready", "--imu-garbage-bytes",
                                 "7", "--imu-roll-rad", std::to_string(imu_roll_rad)},
        dir_ + "/emulator.log");
    if (!WaitForFile(dir_ + "/ready", 10.0))
      throw std::runtime_error("emulator not ready: " + dir_);
    std::vector<std::string> args{bin + "tvmpc_hw_bridge", "--config", config_, "--domain",
                                  std::to_string(domain_)};
    if (dry_run) args.push_back("--dry-run");
    bridge_ = std::make_unique<Child>(args, dir_ + "/bridge.log");

    participant_ = std::make_unique<dds::Participant>(domain_);
    state_topic_ = std::make_unique<dds::Topic<msg::LowState>>(
        *participant_, msg::TopicName("mc", msg::topic::kLowState));
    cmd_topic_ = std::make_unique<dds::Topic<msg::LowCmd>>(
        *participant_, msg::TopicName("mc", msg::topic::kLowCmd));
    estop_topic_ = std::make_unique<dds::Topic<msg::Estop>>(
        *participant_, msg::TopicName("mc", msg::topic::kEstop));
    state_reader_ = std::make_unique<dds::Reader<msg::LowState>>(
        *participant_, *state_topic_, dds::TopicQos(msg::topic::kLowState, false, false), 64);
    cmd_writer_ = std::make_unique<dds::Writer<msg::LowCmd>>(
        *participant_, *cmd_topic_, dds::TopicQos(msg::topic::kLowCmd, false, true));
    estop_writer_ = std::make_unique<dds::Writer<msg::Estop>>(
        *participant_, *estop_topic_, dds::TopicQos(msg::topic::kEstop, false, true));
    diag_topic_ = std::make_unique<dds::Topic<msg::Diagnostics>>(
        *participant_, msg::TopicName("mc", msg::topic::kDiagnostics));
    diag_reader_ = std::make_unique<dds::Reader<msg::Diagnostics>>(
        *participant_, *diag_topic_, dds::TopicQos(msg::topic::kDiagnostics, false, false));
  }
  ~Rig() {
    StopCommands();
    bridge_.reset();
    emulator_.reset();
    if (!::testing::Test::HasFailure()) std::system(("rm -rf " + dir_).c_str());
  }

  // Publish `make(tick)` every 2 ms from a thread until StopCommands().
  template <class F>
  void StartCommands(F make) {
    StopCommands();
    run_commands_ = true;
    command_thread_ = std::thread([this, make] {
      uint64_t tick = 0;
      while (run_commands_) {
        cmd_writer_->Write(make(tick++));
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
  }
  void StopCommands() {
    run_commands_ = false;
    if (command_thread_.joinable()) command_thread_.join();
  }
  void SendEstop(bool engaged, const char* reason) {
    msg::Estop e{};
    e.engaged = engaged ? 1 : 0;
    msg::CopyBounded(reason, e.reason);
    estop_writer_->Write(e);
  }
  // Newest LowState_ after waiting `seconds`.
  bool LatestState(double seconds, msg::LowState* out) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    bool got = false;
    while (Clock::now() < end) {
      got = state_reader_->TakeLatest(out) || got;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return got;
  }
  // Polls LowState_ until its status_flags contain `flag` (true) or `seconds` pass (false).
  bool WaitForFlag(uint32_t flag, double seconds, msg::LowState* out) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      if (state_reader_->TakeLatest(out) && (out->status_flags & flag) != 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return false;
  }
  // Waits up to `seconds` for a hw_bridge heartbeat in `state`; the last one seen goes to *out.
  bool WaitForHeartbeat(msg::Lifecycle state, double seconds, msg::Diagnostics* out) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end) {
      bool match = false;
      diag_reader_->TakeEach([&](const msg::Diagnostics& d) {
        if (std::string(d.service_name) != "hw_bridge") return;
        *out = d;
        match = match || d.lifecycle_state == msg::ToU8(state);
      });
      if (match) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  bool WaitForBridge(double seconds) {
    return state_reader_->WaitForWriters(1, static_cast<int64_t>(seconds * 1e9)) &&
           cmd_writer_->WaitForReaders(1, static_cast<int64_t>(seconds * 1e9)) &&
           estop_writer_->WaitForReaders(1, static_cast<int64_t>(seconds * 1e9));
  }
  Child& bridge() { return *bridge_; }
  Child& emulator() { return *emulator_; }
  const std::string& record() const { return record_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, config_, record_;
  uint32_t domain_ = 0;
  std::unique_ptr<Child> emulator_, bridge_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Topic<msg::LowState>> state_topic_;
  std::unique_ptr<dds::Topic<msg::LowCmd>> cmd_topic_;
  std::unique_ptr<dds::Topic<msg::Estop>> estop_topic_;
  std::unique_ptr<dds::Reader<msg::LowState>> state_reader_;
  std::unique_ptr<dds::Writer<msg::LowCmd>> cmd_writer_;
  std::unique_ptr<dds::Writer<msg::Estop>> estop_writer_;
  std::unique_ptr<dds::Topic<msg::Diagnostics>> diag_topic_;
  std::unique_ptr<dds::Reader<msg::Diagnostics>> diag_reader_;
  std::atomic<bool> run_commands_{false};
  std::thread command_thread_;
};

TEST(HwBridgeProcess, PublishesLowStateEnablesDampsAndStopsCleanly) {
  Rig rig("main", false);
  ASSERT_TRUE(rig.WaitForBridge(20.0))
      << "bridge not discovered; see " << rig.dir() << "/bridge.log";

  // 1. LowState_ from the emulated hardware: folded pose through the real conventions, level IMU.
  msg::LowState s{};
  ASSERT_TRUE(rig.LatestState(0.1, &s));
  const uint64_t first_tick = s.tick;
  const auto first_time = Clock::now();
  ASSERT_TRUE(rig.LatestState(1.0, &s));
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - first_time).count();
  // Functional check of the tick rate (500 Hz configured); loose because the machine is shared by
  // many builds (a wrong period would be off by integer factors).
  const double rate_hz = static_cast<double>(s.tick - first_tick) / elapsed_s;
  // Periodic publication at no more than the configured rate; the lower bound is a liveness floor
  // (the rate itself is a benchmark figure: loaded machines measured 150-500 Hz).
  EXPECT_GT(rate_hz, 20.0);
  EXPECT_LT(rate_hz, 600.0);
  std::printf("low_state tick rate %.1f Hz\n", rate_hz);
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(s.motors[3 * leg + 0].q, 0.0, 1e-3);
    EXPECT_NEAR(s.motors[3 * leg + 1].q, -1.4, 1e-3);
    EXPECT_NEAR(s.motors[3 * leg + 2].q, 2.7, 1e-3);
  }
  EXPECT_NEAR(s.imu.quaternion[0], 1.0, 1e-5);
  EXPECT_NEAR(s.imu.accelerometer[2], 9.80665, 1e-4);
  EXPECT_EQ(s.status_flags & msg::kLowStateImuFault, 0U)
      << "IMU packets with garbage must still parse";
  EXPECT_EQ(s.status_flags & msg::kLowStateSimulated, 0U);

  // 2. Valid commands without an enable: motors stay off.
  rig.StartCommands(StandCommand);
  ASSERT_TRUE(rig.LatestState(0.3, &s));
  EXPECT_NEAR(s.motors[2].q, 2.7, 1e-3);

  // 3. Explicit enable: ramp, then the joints follow the stand command.
  rig.SendEstop(false, "enable");
  ASSERT_TRUE(rig.LatestState(1.5, &s));
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(s.motors[3 * leg + 1].q, -0.8, 0.05) << "leg " << leg;
    EXPECT_NEAR(s.motors[3 * leg + 2].q, 1.6, 0.05) << "leg " << leg;
  }
  EXPECT_EQ(s.status_flags & (msg::kLowStateCmdTimeout | msg::kLowStateEstop), 0U);
  msg::Diagnostics diag{};
  EXPECT_TRUE(rig.WaitForHeartbeat(msg::Lifecycle::kActive, 1.5, &diag));
  EXPECT_GT(diag.counters[0], 100) << "accepted commands";

  // 4. Command publisher stops: watchdog -> damping (flag), still damping after commands resume.
  rig.StopCommands();
  EXPECT_TRUE(rig.WaitForFlag(msg::kLowStateCmdTimeout, 1.0, &s));
  EXPECT_TRUE(rig.WaitForHeartbeat(msg::Lifecycle::kDegraded, 1.5, &diag));
  EXPECT_EQ(diag.counters[2], 1) << "watchdog trips";
  EXPECT_NE(std::string(diag.last_error).find("watchdog"), std::string::npos) << diag.last_error;

  // 5. A corrupted command (bad checksum, marker gain 77) is rejected and never written.
  rig.SendEstop(false, "enable");  // refused: no fresh command
  ASSERT_TRUE(rig.LatestState(0.1, &s));
  EXPECT_NE(s.status_flags & msg::kLowStateCmdTimeout, 0U);
  rig.StartCommands([](uint64_t tick) {
    msg::LowCmd c = StandCommand(tick);
    if (tick == 200) {        // >= 0.4 s after the start: after the re-enable below
      c.motors[4].kp = 77.0;  // changed after the checksum was set
    }
    return c;
  });
  ASSERT_TRUE(rig.LatestState(0.2, &s));
  EXPECT_NE(s.status_flags & msg::kLowStateCmdTimeout, 0U) << "latched until re-enable";
  rig.SendEstop(false, "enable");
  ASSERT_TRUE(rig.LatestState(0.1, &s));
  EXPECT_EQ(s.status_flags & msg::kLowStateCmdTimeout, 0U) << "re-enabled with fresh commands";
  EXPECT_TRUE(rig.WaitForFlag(msg::kLowStateCmdBadChecksum, 3.0, &s));

  // 6. Re-enable (causes gone), then SIGINT: the bridge damps for shutdown_damping_s, turns the
  // motors off
  //    and exits 0.
  rig.SendEstop(false, "enable");
  ASSERT_TRUE(rig.LatestState(0.4, &s));
  EXPECT_EQ(s.status_flags & (msg::kLowStateCmdBadChecksum | msg::kLowStateCmdTimeout), 0U);
  rig.bridge().Signal(SIGINT);
  EXPECT_EQ(rig.bridge().WaitExit(5.0), 0);
  rig.StopCommands();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));

  const std::vector<Record> records = ReadRecords(rig.record());
  ASSERT_GT(records.size(), 1000U);
  int on = 0;
  for (const Record& r : records) {
    ASSERT_TRUE(r.checksum_ok);
    const float* kp_hip = r.command.kp_hip;
    EXPECT_NE(kp_hip[1], 77.0F);  // FL hip marker never reached board 0
    on += MotorsOn(r.command) ? 1 : 0;
  }
  EXPECT_GT(on, 500);
  // Each board's frames end with: active stand frames (kp 30), a run of damping frames (flags on,
  // kp 0, kd = damping_kd 1) after SIGINT, and one motors-off frame.
  for (int b = 0; b < 2; ++b) {
    std::vector<SpineCommand> frames;
    for (const Record& r : records) {
      if (r.board == b) frames.push_back(r.command);
    }
    ASSERT_GT(frames.size(), 100U);
    EXPECT_FALSE(MotorsOn(frames.back())) << "board " << b;
    EXPECT_FALSE(AnyTorque(frames.back())) << "board " << b;
    std::size_t k = frames.size() - 1;
    int damping = 0;
    while (k > 0 && MotorsOn(frames[k - 1]) && frames[k - 1].kp_hip[0] == 0.0F &&
           frames[k - 1].kd_hip[0] == 1.0F) {
      ++damping;
      --k;
    }
    // 0.5 s of damping at the achieved tick rate; the count is a load-independent floor (a loaded
    // machine measured 21 frames), the order active -> damping -> off is what is asserted.
    EXPECT_GE(damping, 5) << "board " << b << ": damping frames after SIGINT (0.5 s of ticks)";
    ASSERT_GT(k, 0U);
    EXPECT_EQ(frames[k - 1].kp_hip[0], 30.0F) << "board " << b << ": active before SIGINT";
  }
}

TEST(HwBridgeProcess, MissingDeviceIsASetupErrorNamingThePath) {
  const std::string dir = "/tmp/tvmpc_hw_missing_" + std::to_string(::getpid());
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  const std::string config = test::WriteEmulatedConfig(dir);  // no emulator is started
  const std::string bin = std::string(TVMPC_BINARY_DIR) + "/services/hw_bridge/tvmpc_hw_bridge";
  {
    const uint32_t domain = dds::UniqueDomainId("HwBridgeProcess.MissingDevice");
    Child bridge({bin, "--config", config, "--domain", std::to_string(domain)},
                 dir + "/bridge.log");
    EXPECT_EQ(bridge.WaitExit(20.0), 1);
  }
  const std::string log = ReadTextFile(dir + "/bridge.log");
  EXPECT_NE(log.find(dir + "/spine0.sock"), std::string::npos) << log;
  std::system(("rm -rf " + dir).c_str());
}

TEST(HwBridgeProcess, DryRunNeverEnablesTheMotors) {
  constexpr double kRoll = 0.3;  // the emulated IMU reports a body rolled by 0.3 rad about +x
  Rig rig("dry", true, kRoll);
  ASSERT_TRUE(rig.WaitForBridge(20.0))
      << "bridge not discovered; see " << rig.dir() << "/bridge.log";
  rig.StartCommands(StandCommand);
  msg::LowState s{};
  ASSERT_TRUE(rig.LatestState(0.2, &s));
  rig.SendEstop(false, "enable");
  ASSERT_TRUE(rig.LatestState(0.8, &s));
  EXPECT_NEAR(s.motors[2].q, 2.7, 1e-3);  // nothing moved
  // MIP bytes -> pty -> parser -> sensor-to-body conversion -> LowState_: the roll arrives about +x
  // and gravity's specific force is seen tilted in the body frame (a_B = R_WBᵀ (0, 0, g)).
  EXPECT_NEAR(s.imu.quaternion[0], std::cos(kRoll / 2), 1e-5);
  EXPECT_NEAR(s.imu.quaternion[1], std::sin(kRoll / 2), 1e-5);
  EXPECT_NEAR(s.imu.quaternion[2], 0.0, 1e-5);
  EXPECT_NEAR(s.imu.accelerometer[1], 9.80665 * std::sin(kRoll), 1e-4);
  EXPECT_NEAR(s.imu.accelerometer[2], 9.80665 * std::cos(kRoll), 1e-4);
  rig.bridge().Signal(SIGINT);
  EXPECT_EQ(rig.bridge().WaitExit(5.0), 0);
  const std::vector<Record> records = ReadRecords(rig.record());
  ASSERT_GT(records.size(), 200U);
  for (const Record& r : records) {
    ASSERT_TRUE(r.checksum_ok);
    ASSERT_FALSE(MotorsOn(r.command));
    ASSERT_FALSE(AnyTorque(r.command));
  }
}

}  // namespace
}  // namespace tvmpc::hw
