#include "sim_bridge/msg_conversion.hpp"

namespace tvmpc::sim {

void FromMsg(const msg::LowCmd& in, LowCmdInput* out) {
  out->tick = in.tick;
  for (int j = 0; j < kNumJoints; ++j) {
    const msg::MotorCmd& m = in.motors[j];
    out->joints[j] = JointCommand{m.mode, m.q, m.dq, m.kp, m.kd, m.tau};
  }
}

void ToMsg(const LowStateOutput& in, uint64_t tick, uint64_t stamp_ns, uint32_t status_flags,
           msg::LowState* out) {
  out->tick = tick;
  out->stamp_ns = stamp_ns;
  for (int j = 0; j < kNumJoints; ++j) {
    out->motors[j].q = in.q[j];
    out->motors[j].dq = in.dq[j];
    out->motors[j].tau_est = in.tau_est[j];
  }
  for (int i = 0; i < 4; ++i) out->imu.quaternion[i] = in.imu_quaternion_wxyz[i];
  for (int i = 0; i < 3; ++i) {
    out->imu.gyroscope[i] = in.gyro_rad_s[i];
    out->imu.accelerometer[i] = in.accel_m_s2[i];
  }
  out->status_flags = status_flags;
}

void ToMsg(const GroundTruthOutput& in, uint64_t tick, uint64_t stamp_ns, msg::GroundTruth* out) {
  out->tick = tick;
  out->stamp_ns = stamp_ns;
  out->sim_time_s = in.sim_time_s;
  const Eigen::Quaterniond& q = in.quaternion_WB;
  out->quaternion[0] = q.w();
  out->quaternion[1] = q.x();
  out->quaternion[2] = q.y();
  out->quaternion[3] = q.z();
  for (int i = 0; i < 3; ++i) {
    out->position[i] = in.position_W[i];
    out->velocity_world[i] = in.velocity_W[i];
    out->omega_world[i] = in.omega_W[i];
  }
  for (int leg = 0; leg < 4; ++leg) {
    for (int i = 0; i < 3; ++i) {
      out->foot_position_world[3 * leg + i] = in.foot_position_W[leg][i];
      out->contact_force_world[3 * leg + i] = in.foot_force_W[leg][i];
    }
    out->contact[leg] = in.foot_contact[leg] ? 1 : 0;
  }
  out->kinetic_energy = in.kinetic_energy_j;
  out->potential_energy = in.potential_energy_j;
  for (int j = 0; j < kNumJoints; ++j) {
    out->q[j] = in.q[j];
    out->dq[j] = in.dq[j];
  }
}

}  // namespace tvmpc::sim
