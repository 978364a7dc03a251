#include "services/wbc/tests/sim_loop.hpp"

namespace tvmpc::wbc_service::testing {

std::string SourcePath(const std::string& relative) { return std::string(TVMPC_SOURCE_DIR) + "/" + relative; }



namespace {
sim::SimConfig QuietSimConfig() {
  sim::SimConfig c = sim::LoadSimConfig(SourcePath("configs/sim_bridge.yaml"));
  c.imu.gyro_noise_std_rad_s = 0.0;
  c.imu.accel_noise_std_m_s2 = 0.0;
  c.imu.orientation_noise_std_rad = 0.0;
  c.encoders.q_noise_std_rad = 0.0;
  c.encoders.dq_noise_std_rad_s = 0.0;
  c.initial.pose = sim::InitialPose::kFolded;
  return c;
}
}  // namespace

SimLoop::SimLoop(const WbcConfig& config) : core_(config) {
  const sim::SimConfig sim_config = QuietSimConfig();
  sim_ = std::make_unique<sim::SimCore>(sim_config, sim::LoadTerrain(sim_config.terrain_file));
  sim_->GetGroundTruth(&truth_);
}

void SimLoop::Command(ControlMode mode, double height_m, double roll_rad, double pitch_rad) {
  pending_.sequence = ++sequence_;
  pending_.mode = mode;
  pending_.body_height_m = height_m;
  pending_.roll_rad = roll_rad;
  pending_.pitch_rad = pitch_rad;
  has_pending_ = true;
}

void SimLoop::Tick(const PlanData* plan, const HighCommandInput* command) {
  sim_->Sense(&low_state_);
  sim_->GetGroundTruth(&truth_);
  WbcInputs in;
  in.tick = low_state_.tick;
  for (int j = 0; j < wbc::kNumJoints; ++j) {
    in.joints.q(j) = low_state_.q[static_cast<size_t>(j)];
    in.joints.dq(j) = low_state_.dq[static_cast<size_t>(j)];
  }
  in.has_body_state = true;
  in.body.tick = truth_.tick;
  in.body.position_W = truth_.position_W;
  in.body.velocity_W = truth_.velocity_W;
  in.body.orientation = truth_.quaternion_WB;
  in.body.omega_B = truth_.quaternion_WB.conjugate() * truth_.omega_W;
  in.new_plan = plan;
  in.new_command = command != nullptr ? command : (has_pending_ ? &pending_ : nullptr);
  core_.Step(in, &out_);
  has_pending_ = false;
  sim::LowCmdInput cmd;
  cmd.tick = in.tick;
  for (int j = 0; j < wbc::kNumJoints; ++j) {
    const MotorCommand& m = out_.motors[static_cast<size_t>(j)];
    cmd.joints[static_cast<size_t>(j)] = sim::JointCommand{m.mode, m.q, m.dq, m.kp, m.kd, m.tau};
  }
  sim_->Step(cmd);
}

void SimLoop::Run(double seconds) {
  const auto ticks = static_cast<int>(seconds / core_.tick_s() + 0.5);
  for (int i = 0; i < ticks; ++i) Tick();
}

PlanData SimLoop::ConstantStancePlan(uint64_t tick, const Eigen::Vector3d& position_W,
                                     const Eigen::Quaterniond& q) const {
  PlanData plan;
  plan.tick = tick;
  plan.dt_s = core_.tick_s() * core_.config().planner.mpc_period_ticks;
  plan.horizon = 10;
  const double fz = core_.robot_model().total_mass_kg * 9.81 / 4.0;
  for (int k = 0; k < plan.horizon; ++k) {
    for (auto& f : plan.force_W[static_cast<size_t>(k)]) f = Eigen::Vector3d(0, 0, fz);
    plan.stance[static_cast<size_t>(k)] = {true, true, true, true};
  }
  for (int k = 0; k <= plan.horizon; ++k) {
    auto& x = plan.predicted[static_cast<size_t>(k)];
    x.setZero();
    x.head<3>() = position_W;
    x.tail<4>() << q.w(), q.x(), q.y(), q.z();
  }
  for (int leg = 0; leg < kPlanLegs; ++leg) {
    plan.plane_rotation[static_cast<size_t>(leg)].setIdentity();
    plan.swing_duration_s[static_cast<size_t>(leg)] = 0.13;
  }
  return plan;
}

}  // namespace tvmpc::wbc_service::testing
