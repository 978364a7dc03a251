#include "services/hw_bridge/emulator/spine_board_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <sys/socket.h>

namespace tvmpc::hw::emulator {

SpineBoardEmulator::SpineBoardEmulator(int board, const JointConventions& conventions,
                                       const MotorModelConfig& model, const JointVector& q0_robot)
    : board_(board), conventions_(conventions), model_(model) {
  JointMeasurements m;
  m.q = q0_robot;
  SpineData data{};
  ToBoardData(conventions_, m, board_, &data);
  const float* q[3] = {data.q_abad, data.q_hip, data.q_knee};
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    for (int j = 0; j < 3; ++j) q_[static_cast<size_t>(3 * slot + j)] = q[j][slot];
  }
}

SpineData SpineBoardEmulator::CurrentData() const {
  SpineData data{};
  float* q[3] = {data.q_abad, data.q_hip, data.q_knee};
  float* qd[3] = {data.qd_abad, data.qd_hip, data.qd_knee};
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    for (int j = 0; j < 3; ++j) {
      q[j][slot] = static_cast<float>(q_[static_cast<size_t>(3 * slot + j)]);
      qd[j][slot] = static_cast<float>(qd_[static_cast<size_t>(3 * slot + j)]);
    }
    data.flags[slot] = command_.flags[slot];
  }
  return data;
}

JointMeasurements SpineBoardEmulator::RobotState() const {
  JointMeasurements m;
  FromBoardData(conventions_, CurrentData(), board_, &m);
  return m;
}

void SpineBoardEmulator::Exchange(const uint8_t* command, std::size_t n, uint8_t* reply) {
  // 1. The reply leaves while the command arrives: prepare it from the current state first.
  const SpineData data = CurrentData();
  std::memset(reply, 0, n);
  if (n >= kSpineDataBytes) PackSpineData(data, reply);
  if (corrupt_next_ && n >= kSpineDataBytes) {
    reply[5] ^= 0x10;
    corrupt_next_ = false;
  }

  // 2. Record and decode the command.
  RecordedFrame record;
  const std::size_t copy = std::min(n, record.bytes.size());
  std::memcpy(record.bytes.data(), command, copy);
  SpineCommand decoded{};
  record.checksum_ok = n == kSpineTransferBytes && UnpackSpineCommand(command, &decoded);
  last_frame_ = record;
  ++frames_received_;
  if (keep_frames_) frames_.push_back(record);
  if (record.checksum_ok) command_ = decoded;

  // 3. Advance the motors by one control period under the command in force.
  Integrate(command_);
}

void SpineBoardEmulator::Integrate(const SpineCommand& c) {
  const float* q_des[3] = {c.q_des_abad, c.q_des_hip, c.q_des_knee};
  const float* qd_des[3] = {c.qd_des_abad, c.qd_des_hip, c.qd_des_knee};
  const float* kp[3] = {c.kp_abad, c.kp_hip, c.kp_knee};
  const float* kd[3] = {c.kd_abad, c.kd_hip, c.kd_knee};
  const float* tau_ff[3] = {c.tau_abad_ff, c.tau_hip_ff, c.tau_knee_ff};
  const double h = model_.period_s / model_.substeps;
  for (int step = 0; step < model_.substeps; ++step) {
    for (int slot = 0; slot < kLegsPerBoard; ++slot) {
      const int leg = board_ * kLegsPerBoard + slot;
      const bool on = (c.flags[slot] & kSpineFlagEnable) != 0;
      for (int j = 0; j < 3; ++j) {
        const auto k = static_cast<size_t>(3 * slot + j);
        double tau = 0.0;
        if (on) {
          const double limit =
              conventions_.torque_limit_nm[j] * std::abs(conventions_.Scale(leg, j));
          tau = kp[j][slot] * (q_des[j][slot] - q_[k]) + kd[j][slot] * (qd_des[j][slot] - qd_[k]) +
                tau_ff[j][slot];
          tau = std::clamp(tau, -limit, limit);
        }
        const double qdd = (tau - model_.damping[j] * qd_[k]) / model_.inertia[j];
        qd_[k] += h * qdd;
        q_[k] += h * qd_[k];
      }
    }
  }
}

bool ServeOneTransfer(int fd, SpineBoardEmulator* board) {
  uint8_t in[2 * kSpineTransferBytes];
  const ssize_t n = ::recv(fd, in, sizeof(in), 0);
  if (n <= 0) return false;
  uint8_t out[2 * kSpineTransferBytes];
  board->Exchange(in, static_cast<std::size_t>(n), out);
  return ::send(fd, out, static_cast<std::size_t>(n), MSG_NOSIGNAL) == n;
}

}  // namespace tvmpc::hw::emulator
