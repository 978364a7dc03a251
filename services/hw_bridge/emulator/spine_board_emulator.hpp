#pragma once
// EMULATED SPIne board (two legs, six motors) for tests and bring-up rehearsal without the robot.
//
// It answers the same byte frames as the real board: each Exchange() receives one 132-byte command
// transfer and returns one 132-byte reply whose first 60 bytes are a data frame (rest zero). As a
// real SPI slave, the reply is the data prepared BEFORE the command is decoded (the state at the
// start of the transfer); the command then drives the motor model for one control period. Every
// received transfer is RECORDED (raw bytes
// + checksum verdict) so tests can prove what was, and was not, written to the "hardware".
//
// Motor model per joint, in board units: J q̈ = τ − b q̇ with τ = clamp(kp (q_des − q) + kd (q̇_des −
// q̇) + τ_ff, ±τ_max) when the leg's enable flag is set, τ = 0 otherwise (motors off: joints only
// damped by b). Integrated by semi-implicit Euler in `substeps` steps per period (the real drivers
// run their PD at 40 kHz). A frame with a bad checksum is recorded and ignored (the previous
// command stays in force).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "services/hw_bridge/joint_conventions.hpp"
#include "services/hw_bridge/spine_frames.hpp"

namespace tvmpc::hw::emulator {

struct MotorModelConfig {
  double period_s = 0.002;  // simulated time advanced per exchange [s]
  int substeps = 20;
  JointTypeVector inertia{0.02, 0.02, 0.02};  // board-side inertia per joint type [kg·m²]
  JointTypeVector damping{0.05, 0.05, 0.05};  // board-side viscous damping [N·m·s/rad]
};

struct RecordedFrame {
  SpineTransferBytes bytes{};  // exactly what arrived on the emulated MOSI line
  bool checksum_ok = false;
};

class SpineBoardEmulator {
 public:
  // q0_robot: initial robot-side joint angles (all 12; only this board's six are used).
  SpineBoardEmulator(int board, const JointConventions& conventions, const MotorModelConfig& model,
                     const JointVector& q0_robot);

  // One full-duplex transfer: `command` (n bytes in) -> `reply` (n bytes out). n must be
  // kSpineTransferBytes; a transfer of another length is recorded as bad and answered with zeros.
  void Exchange(const uint8_t* command, std::size_t n, uint8_t* reply);

  // Test hook: flip one bit of the data frame in the next reply (bad checksum on the bridge side).
  void CorruptNextReply() { corrupt_next_ = true; }

  // All received transfers (if keep_frames) and the latest one (always).
  const std::vector<RecordedFrame>& frames() const { return frames_; }
  const RecordedFrame& last_frame() const { return last_frame_; }
  uint64_t frames_received() const { return frames_received_; }
  // A long-running emulator process streams frames to a file instead of keeping them in memory.
  void set_keep_frames(bool keep) { keep_frames_ = keep; }
  int board() const { return board_; }
  // Robot-side joint state of this board's legs (others zero).
  JointMeasurements RobotState() const;

 private:
  void Integrate(const SpineCommand& command);
  SpineData CurrentData() const;  // data frame of the current state (checksum not yet set)

  int board_;
  JointConventions conventions_;
  MotorModelConfig model_;
  std::array<double, 6>
      q_{};  // board units, slot-major: [leg0 abad, hip, knee, leg1 abad, hip, knee]
  std::array<double, 6> qd_{};
  SpineCommand command_{};  // command in force (all zero = motors off)
  bool corrupt_next_ = false;
  std::vector<RecordedFrame> frames_;
  RecordedFrame last_frame_;
  uint64_t frames_received_ = 0;
  bool keep_frames_ = true;
};

// Serve one transfer on a connected SOCK_SEQPACKET socket: receive one datagram, Exchange(), send
// the reply. Returns false if the peer closed or the socket failed.
bool ServeOneTransfer(int fd, SpineBoardEmulator* board);

}  // namespace tvmpc::hw::emulator
