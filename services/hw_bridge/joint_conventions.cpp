#include "services/hw_bridge/joint_conventions.hpp"

#include <algorithm>

namespace tvmpc::hw {

double JointConventions::Scale(int leg, int joint_type) const {
  switch (joint_type) {
    case 0:
      return abad_sign[leg];
    case 1:
      return hip_sign[leg];
    default:
      return knee_scale[leg];
  }
}

double JointConventions::Offset(int leg, int joint_type) const {
  switch (joint_type) {
    case 0:
      return 0.0;
    case 1:
      return hip_offset_rad[leg];
    default:
      return knee_offset_rad[leg];
  }
}

namespace {

// Pointers to the per-joint-type arrays of a frame, so the conversions loop over joint types.
struct CommandFields {
  float* q[3];
  float* qd[3];
  float* kp[3];
  float* kd[3];
  float* tau[3];
};

template <class Command>
CommandFields Fields(Command* c) {
  return {{c->q_des_abad, c->q_des_hip, c->q_des_knee},
          {c->qd_des_abad, c->qd_des_hip, c->qd_des_knee},
          {c->kp_abad, c->kp_hip, c->kp_knee},
          {c->kd_abad, c->kd_hip, c->kd_knee},
          {c->tau_abad_ff, c->tau_hip_ff, c->tau_knee_ff}};
}

}  // namespace

void ToBoardCommand(const JointConventions& conv, const JointCommands& cmd, int board,
                    SpineCommand* out) {
  CommandFields f = Fields(out);
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = board * kLegsPerBoard + slot;
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * leg + j;
      const double s = conv.Scale(leg, j);
      const double o = conv.Offset(leg, j);
      const double limit = conv.torque_limit_nm[j];
      const double tau = std::clamp(cmd.tau_ff[i], -limit, limit);
      f.q[j][slot] = static_cast<float>(cmd.q_des[i] / s + o);
      f.qd[j][slot] = static_cast<float>(cmd.qd_des[i] / s);
      f.kp[j][slot] = static_cast<float>(cmd.kp[i] * s * s);
      f.kd[j][slot] = static_cast<float>(cmd.kd[i] * s * s);
      f.tau[j][slot] = static_cast<float>(tau * s);
    }
    out->flags[slot] = cmd.leg_enabled[leg] ? kSpineFlagEnable : 0;
  }
  out->checksum = 0;
}

void FromBoardCommand(const JointConventions& conv, const SpineCommand& command, int board,
                      JointCommands* out) {
  SpineCommand copy = command;
  CommandFields f = Fields(&copy);
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = board * kLegsPerBoard + slot;
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * leg + j;
      const double s = conv.Scale(leg, j);
      const double o = conv.Offset(leg, j);
      out->q_des[i] = (f.q[j][slot] - o) * s;
      out->qd_des[i] = f.qd[j][slot] * s;
      out->kp[i] = f.kp[j][slot] / (s * s);
      out->kd[i] = f.kd[j][slot] / (s * s);
      out->tau_ff[i] = f.tau[j][slot] / s;
    }
    out->leg_enabled[leg] = (command.flags[slot] & kSpineFlagEnable) != 0;
  }
}

void FromBoardData(const JointConventions& conv, const SpineData& data, int board,
                   JointMeasurements* out) {
  const float* q[3] = {data.q_abad, data.q_hip, data.q_knee};
  const float* qd[3] = {data.qd_abad, data.qd_hip, data.qd_knee};
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = board * kLegsPerBoard + slot;
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * leg + j;
      const double s = conv.Scale(leg, j);
      out->q[i] = (q[j][slot] - conv.Offset(leg, j)) * s;
      out->qd[i] = qd[j][slot] * s;
    }
  }
}

void ToBoardData(const JointConventions& conv, const JointMeasurements& m, int board,
                 SpineData* out) {
  float* q[3] = {out->q_abad, out->q_hip, out->q_knee};
  float* qd[3] = {out->qd_abad, out->qd_hip, out->qd_knee};
  for (int slot = 0; slot < kLegsPerBoard; ++slot) {
    const int leg = board * kLegsPerBoard + slot;
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * leg + j;
      const double s = conv.Scale(leg, j);
      q[j][slot] = static_cast<float>(m.q[i] / s + conv.Offset(leg, j));
      qd[j][slot] = static_cast<float>(m.qd[i] / s);
    }
    out->flags[slot] = 0;
  }
  out->checksum = 0;
}

}  // namespace tvmpc::hw
