// SpineDevice + bridge core against emulated boards over socketpair(SOCK_SEQPACKET), the same byte
// frames as on the real SPI bus. Frame records of the emulator prove what was written to the
// "hardware".
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <memory>
#include <thread>

#include "common/service/allocation_counter.hpp"
#include "services/hw_bridge/emulator/spine_board_emulator.hpp"
#include "services/hw_bridge/hw_bridge_core.hpp"
#include "services/hw_bridge/spine_device.hpp"

namespace tvmpc::hw {
namespace {

JointVector FoldedPose() {
  JointVector q;
  for (int leg = 0; leg < kNumLegs; ++leg) q.segment<3>(3 * leg) << 0.0, -1.4, 2.7;
  return q;
}

// Two emulated boards, each served by its own thread on one end of a socketpair.
class EmulatedRig {
 public:
  EmulatedRig() {
    for (int b = 0; b < kNumBoards; ++b) {
      int fds[2];
      if (::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0)
        throw std::runtime_error("socketpair");
      bridge_fds_[static_cast<size_t>(b)] = fds[0];
      emu_fds_[static_cast<size_t>(b)] = fds[1];
      boards_[static_cast<size_t>(b)] = std::make_unique<emulator::SpineBoardEmulator>(
          b, conventions_, emulator::MotorModelConfig{}, FoldedPose());
    }
    device_ =
        std::make_unique<SpineDevice>(conventions_, [this](int b) -> std::unique_ptr<SpiTransport> {
          return std::make_unique<SocketTransport>(bridge_fds_[static_cast<size_t>(b)], 200);
        });
    for (int b = 0; b < kNumBoards; ++b) {
      threads_[static_cast<size_t>(b)] = std::thread([this, b] {
        while (emulator::ServeOneTransfer(emu_fds_[static_cast<size_t>(b)],
                                          boards_[static_cast<size_t>(b)].get())) {
        }
      });
    }
  }
  // Deactivates (motors-off frame), closes the bridge side and joins the emulator threads;
  // afterwards the frame records can be read.
  void Stop() {
    if (!device_) return;
    device_->Deactivate();
    device_.reset();  // closes bridge fds -> emulator recv returns 0
    for (auto& t : threads_) t.join();
    for (int fd : emu_fds_) ::close(fd);
  }
  ~EmulatedRig() { Stop(); }

  SpineDevice& device() { return *device_; }
  emulator::SpineBoardEmulator& board(int b) { return *boards_[static_cast<size_t>(b)]; }
  const JointConventions& conventions() const { return conventions_; }

 private:
  JointConventions conventions_;
  std::array<int, kNumBoards> bridge_fds_{};
  std::array<int, kNumBoards> emu_fds_{};
  std::array<std::unique_ptr<emulator::SpineBoardEmulator>, kNumBoards> boards_;
  std::unique_ptr<SpineDevice> device_;
  std::array<std::thread, kNumBoards> threads_;
};

TEST(SpineDevice, ReadsInitialPoseAndDrivesJointsToTarget) {
  EmulatedRig rig;
  rig.device().Configure();
  rig.device().Activate();
  JointMeasurements m;
  ASSERT_EQ(rig.device().Read(&m), DeviceStatus::kOk);
  EXPECT_LT((m.q - FoldedPose()).cwiseAbs().maxCoeff(), 1e-5);

  JointCommands c;
  for (int leg = 0; leg < kNumLegs; ++leg) c.q_des.segment<3>(3 * leg) << 0.1, -0.8, 1.6;
  c.kp.setConstant(30.0);
  c.kd.setConstant(1.0);
  c.leg_enabled.fill(true);
  for (int k = 0; k < 500; ++k) ASSERT_EQ(rig.device().Write(c), DeviceStatus::kOk);
  ASSERT_EQ(rig.device().Read(&m), DeviceStatus::kOk);
  EXPECT_LT((m.q - c.q_des).cwiseAbs().maxCoeff(), 0.01) << m.q.transpose();
  rig.Stop();

  // Every recorded frame is valid; frame 0 is the activation frame (motors off), the last one the
  // deactivation frame; the ones between decode back to exactly the commands that were written.
  for (int b = 0; b < kNumBoards; ++b) {
    const auto& frames = rig.board(b).frames();
    ASSERT_EQ(frames.size(), 502U);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      SpineCommand frame{};
      ASSERT_TRUE(UnpackSpineCommand(frames[k].bytes.data(), &frame));
      JointCommands decoded;
      FromBoardCommand(rig.conventions(), frame, b, &decoded);
      const bool on = k != 0 && k != frames.size() - 1;
      for (int slot = 0; slot < 2; ++slot) {
        const int leg = 2 * b + slot;
        EXPECT_EQ(decoded.leg_enabled[static_cast<size_t>(leg)], on);
        if (on) {
          EXPECT_LT((decoded.q_des.segment<3>(3 * leg) - c.q_des.segment<3>(3 * leg)).norm(), 1e-5);
        }
      }
    }
  }
}

TEST(SpineDevice, CorruptReplyMarksBoardInvalid) {
  EmulatedRig rig;
  rig.device().Configure();
  rig.device().Activate();
  JointMeasurements before;
  rig.device().Read(&before);
  rig.board(1).CorruptNextReply();
  JointCommands off;
  EXPECT_EQ(rig.device().Write(off), DeviceStatus::kError);
  JointMeasurements m;
  EXPECT_EQ(rig.device().Read(&m), DeviceStatus::kError);
  EXPECT_TRUE(m.board_valid[0]);
  EXPECT_FALSE(m.board_valid[1]);
  EXPECT_EQ(rig.device().counters().bad_checksums[1], 1U);
  EXPECT_EQ(rig.device().counters().bad_checksums[0], 0U);
  EXPECT_EQ(m.q, before.q);  // invalid data was not used
  EXPECT_EQ(rig.device().Write(off), DeviceStatus::kOk);
  EXPECT_EQ(rig.device().counters().consecutive_failures[1], 0U);
}

// Core + device + emulated boards: a bad command in the middle of a stream is never written; the
// frames after it are damping frames.
TEST(SpineDevice, BadCommandNeverReachesTheBoards) {
  EmulatedRig rig;
  rig.device().Configure();
  rig.device().Activate();
  SafetyConfig safety;
  safety.enable_ramp_s = 0.0;
  HwBridgeCore core(safety);
  LowCommand good;
  for (int i = 0; i < kNumJoints; ++i) {
    good.motors[static_cast<size_t>(i)] = {
        1, (i % 3 == 1) ? -1.4 : (i % 3 == 2 ? 2.7 : 0.0), 0.0, 20.0, 0.5, 1.0};
  }
  good.checksum_ok = true;
  LowCommand bad = good;
  bad.motors[4].tau = std::numeric_limits<double>::quiet_NaN();
  bad.motors[4].kp = 77.0;  // marker
  HwBridgeOutputs out;
  double now = 0.0;
  for (int k = 0; k < 40; ++k) {
    now += 0.002;
    HwBridgeInputs in;
    in.now_s = now;
    in.spine_status = rig.device().Read(&in.joints);
    in.command = (k == 20) ? &bad : &good;
    in.command_received_s = now;
    in.enable_request = k == 0;
    core.Step(in, &out);
    rig.device().Write(out.commands);
  }
  EXPECT_EQ(out.mode, SafetyMode::kDamping);
  EXPECT_NE(out.faults & fault::kInvalidCommand, 0U);
  rig.Stop();
  const auto& frames = rig.board(0).frames();  // motor 4 = FL hip, board 0 slot 1
  ASSERT_EQ(frames.size(), 42U);
  for (std::size_t k = 1; k + 1 < frames.size(); ++k) {
    SpineCommand f{};
    ASSERT_TRUE(UnpackSpineCommand(frames[k].bytes.data(), &f));
    EXPECT_TRUE(std::isfinite(f.tau_hip_ff[1])) << "frame " << k;
    EXPECT_NE(f.kp_hip[1], 77.0F) << "frame " << k;
    const std::size_t step = k - 1;  // core step that produced this frame
    if (step >= 20) {
      EXPECT_EQ(f.kp_hip[1], 0.0F) << "frame " << k;
      EXPECT_EQ(f.tau_hip_ff[1], 0.0F) << "frame " << k;
      EXPECT_EQ(f.flags[1], kSpineFlagEnable);
    } else {
      EXPECT_EQ(f.kp_hip[1], 20.0F) << "frame " << k;
    }
  }
}

TEST(HwBridgeCore, StepDoesNotAllocateAndReportsFlags) {
  SafetyConfig safety;
  HwBridgeCore core(safety);
  HwBridgeInputs in;
  in.spine_status = DeviceStatus::kOk;
  in.imu_status = DeviceStatus::kStale;
  LowCommand cmd;
  cmd.checksum_ok = false;
  in.command = &cmd;
  HwBridgeOutputs out;
  core.Step(in, &out);
  const int64_t allocations_before = tvmpc::testing::AllocationCount();
  for (int k = 0; k < 100; ++k) {
    in.now_s += 0.002;
    core.Step(in, &out);
  }
  EXPECT_EQ(tvmpc::testing::AllocationCount() - allocations_before, 0);
  EXPECT_TRUE(out.low_state.imu_fault);
  EXPECT_TRUE(out.low_state.cmd_bad_checksum);
  EXPECT_FALSE(out.low_state.motor_fault);
  EXPECT_EQ(out.low_state.tick, 100U);
  EXPECT_EQ(out.mode, SafetyMode::kDisabled);
}

}  // namespace
}  // namespace tvmpc::hw
