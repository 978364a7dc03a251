// Per-tick CPU cost of the bridge's pure parts (run on demand; figures, no assertions):
// safety/core step, command conversion + packing for both boards, data unpacking, MIP parsing,
// and a full tick against in-process emulated boards (no sockets).
#include <benchmark/benchmark.h>

#include <vector>

#include "services/hw_bridge/emulator/spine_board_emulator.hpp"
#include "services/hw_bridge/hw_bridge_core.hpp"
#include "services/hw_bridge/mip_protocol.hpp"
#include "services/hw_bridge/spine_device.hpp"

namespace tvmpc::hw {
namespace {

LowCommand Stand() {
  LowCommand c;
  for (int i = 0; i < kNumJoints; ++i)
    c.motors[static_cast<size_t>(i)] = {1,  (i % 3 == 2) ? 1.6 : -0.8 * (i % 3), 0.0, 30.0, 1.0,
                                        0.5};
  c.checksum_ok = true;
  return c;
}

void BM_CoreStep(benchmark::State& state) {
  SafetyConfig safety;
  safety.enable_on_start = true;
  HwBridgeCore core(safety);
  const LowCommand cmd = Stand();
  HwBridgeInputs in;
  in.spine_status = DeviceStatus::kOk;
  in.imu_status = DeviceStatus::kOk;
  in.joints.q = JointVector::Constant(0.5);
  in.command = &cmd;
  HwBridgeOutputs out;
  for (auto _ : state) {
    in.now_s += 0.002;
    in.command_received_s = in.now_s;
    core.Step(in, &out);
    benchmark::DoNotOptimize(out.commands.kp[0]);
  }
}
BENCHMARK(BM_CoreStep);

void BM_PackBothBoards(benchmark::State& state) {
  const JointConventions conv;
  JointCommands c;
  c.kp.setConstant(30.0);
  uint8_t bytes[kSpineCommandBytes];
  for (auto _ : state) {
    for (int b = 0; b < kNumBoards; ++b) {
      SpineCommand frame{};
      ToBoardCommand(conv, c, b, &frame);
      PackSpineCommand(frame, bytes);
      benchmark::DoNotOptimize(bytes[0]);
    }
  }
}
BENCHMARK(BM_PackBothBoards);

void BM_UnpackBothBoards(benchmark::State& state) {
  const JointConventions conv;
  SpineData d{};
  uint8_t bytes[kSpineDataBytes];
  PackSpineData(d, bytes);
  JointMeasurements m;
  for (auto _ : state) {
    for (int b = 0; b < kNumBoards; ++b) {
      SpineData out{};
      benchmark::DoNotOptimize(UnpackSpineData(bytes, &out));
      FromBoardData(conv, out, b, &m);
    }
    benchmark::DoNotOptimize(m.q[0]);
  }
}
BENCHMARK(BM_UnpackBothBoards);

void BM_MipParsePacket(benchmark::State& state) {
  MipImuSample s;
  s.has_accel = s.has_gyro = s.has_quaternion = true;
  uint8_t packet[kMipMaxPacketBytes];
  const std::size_t n = EncodeMipImuPacket(s, packet, sizeof(packet));
  MipParser parser;
  MipImuSample out;
  for (auto _ : state) benchmark::DoNotOptimize(parser.Feed(packet, n, &out));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * n));
}
BENCHMARK(BM_MipParsePacket);

// In-process transport straight into an emulated board (measures the bridge side plus the motor
// model).
class DirectTransport final : public SpiTransport {
 public:
  explicit DirectTransport(emulator::SpineBoardEmulator* board) : board_(board) {}
  TransferStatus Transfer(const uint8_t* tx, uint8_t* rx, std::size_t n) override {
    board_->Exchange(tx, n, rx);
    return TransferStatus::kOk;
  }

 private:
  emulator::SpineBoardEmulator* board_;
};

void BM_FullTickInProcess(benchmark::State& state) {
  const JointConventions conv;
  std::vector<emulator::SpineBoardEmulator> boards;
  for (int b = 0; b < kNumBoards; ++b)
    boards.emplace_back(b, conv, emulator::MotorModelConfig{}, JointVector::Constant(0.5));
  for (auto& b : boards) b.set_keep_frames(false);
  SpineDevice device(conv, [&boards](int b) -> std::unique_ptr<SpiTransport> {
    return std::make_unique<DirectTransport>(&boards[static_cast<size_t>(b)]);
  });
  device.Configure();
  device.Activate();
  SafetyConfig safety;
  safety.enable_on_start = true;
  HwBridgeCore core(safety);
  const LowCommand cmd = Stand();
  HwBridgeInputs in;
  in.command = &cmd;
  HwBridgeOutputs out;
  for (auto _ : state) {
    in.now_s += 0.002;
    in.command_received_s = in.now_s;
    in.spine_status = device.Read(&in.joints);
    core.Step(in, &out);
    device.Write(out.commands);
  }
}
BENCHMARK(BM_FullTickInProcess);

}  // namespace
}  // namespace tvmpc::hw

BENCHMARK_MAIN();
