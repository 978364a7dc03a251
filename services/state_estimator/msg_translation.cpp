#include "services/state_estimator/msg_translation.hpp"

namespace tvmpc::estimator {

void FromMsg(const msg::LowState& s, EstimatorInputs* in) {
  in->tick = s.tick;
  in->stamp_ns = s.stamp_ns;
  for (int i = 0; i < 12; ++i) {
    in->q[i] = s.motors[i].q;
    in->dq[i] = s.motors[i].dq;
  }
  in->imu.q_WI = Eigen::Quaterniond(s.imu.quaternion[0], s.imu.quaternion[1], s.imu.quaternion[2],
                                    s.imu.quaternion[3]);
  in->imu.gyro_I = Eigen::Vector3d(s.imu.gyroscope[0], s.imu.gyroscope[1], s.imu.gyroscope[2]);
  in->imu.accel_I = Eigen::Vector3d(s.imu.accelerometer[0], s.imu.accelerometer[1], s.imu.accelerometer[2]);
}

void TimingFromPlan(const msg::MpcPlan& plan, estimation::GaitTiming* timing) {
  for (int leg = 0; leg < 4; ++leg) {
    timing->phase[leg] = plan.swing.phase[leg];
    timing->swing_duration_s[leg] = plan.swing.swing_duration_s[leg];
    timing->stance_duration_s[leg] = plan.swing.stance_duration_s[leg];
    timing->in_swing[leg] = plan.swing.in_swing[leg] != 0;
  }
}

void ToMsg(const BodyEstimate& e, msg::BodyState* out) {
  out->tick = e.tick;
  out->stamp_ns = e.stamp_ns;
  for (int i = 0; i < 3; ++i) {
    out->position[i] = e.position_W(i);
    out->velocity[i] = e.velocity_W(i);
    out->omega_world[i] = e.omega_W(i);
    out->omega_body[i] = e.omega_B(i);
    out->terrain.normal[i] = e.terrain.normal(i);
  }
  out->quaternion[0] = e.q_WB.w();
  out->quaternion[1] = e.q_WB.x();
  out->quaternion[2] = e.q_WB.y();
  out->quaternion[3] = e.q_WB.z();
  for (int leg = 0; leg < 4; ++leg) {
    for (int i = 0; i < 3; ++i) {
      out->foot_position_world[3 * leg + i] = e.foot_position_W[leg](i);
      out->foot_velocity_world[3 * leg + i] = e.foot_velocity_W[leg](i);
    }
    out->contact_estimate[leg] = e.contact[leg];
  }
  out->terrain.offset = e.terrain.offset;
  out->terrain.quality = e.terrain.quality;
  out->status = static_cast<uint32_t>(e.status);
}

}  // namespace tvmpc::estimator
