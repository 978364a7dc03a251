#include "services/state_estimator/estimator_core.hpp"

#include <cmath>

#include "common/model/leg_kinematics.hpp"

namespace tvmpc::estimator {

namespace {
estimation::KalmanParams WithFootRadius(estimation::KalmanParams p, double radius) {
  p.foot_radius_m = radius;
  return p;
}
}  // namespace

EstimatorCore::EstimatorCore(const model::RobotModel& model, const EstimatorConfig& config)
    : model_(model),
      config_(config),
      orientation_(config.R_BI, config.remove_initial_yaw, -model.gravity_W.z()),
      filter_(WithFootRadius(config.kalman, model.foot_radius_m)),
      plane_fit_(config.plane_fit) {}

bool EstimatorCore::Finite(const EstimatorInputs& in) const {
  for (int i = 0; i < 12; ++i)
    if (!std::isfinite(in.q[i]) || !std::isfinite(in.dq[i])) return false;
  return in.imu.q_WI.coeffs().allFinite() && in.imu.gyro_I.allFinite() && in.imu.accel_I.allFinite() &&
         in.imu.q_WI.norm() > 0.5;
}

void EstimatorCore::MarkStale(BodyEstimate* out) const {
  *out = last_;
  out->status = EstimateStatus::kStaleInput;
}

void EstimatorCore::Step(const EstimatorInputs& in, BodyEstimate* out) {
  ++counters_.samples;
  if (!Finite(in)) {
    ++counters_.rejected_nan;
    *out = last_;
    out->tick = in.tick;
    out->stamp_ns = in.stamp_ns;
    out->status = EstimateStatus::kRejectedNan;
    return;
  }
  const estimation::OrientationEstimate orient = orientation_.Update(in.imu);

  // Contact trust: the planner's timing advanced to this tick, or all stance without a fresh plan.
  std::array<double, 4> trust = {1.0, 1.0, 1.0, 1.0};
  if (in.has_plan_timing && in.tick >= in.plan_tick) {
    const double elapsed = static_cast<double>(in.tick - in.plan_tick) * config_.tick_s;
    if (elapsed <= config_.plan_timeout_s) {
      trust = estimation::ContactTrust(in.plan_timing, elapsed, config_.contact_ramp_fraction);
    }
  }

  // Ground normal in the trunk frame, for the rolling contact point of each foot.
  const Eigen::Vector3d n_B = orient.R_WB.transpose() * plane_fit_.plane().normal;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d q_leg(in.q[3 * leg], in.q[3 * leg + 1], in.q[3 * leg + 2]);
    const Eigen::Vector3d dq_leg(in.dq[3 * leg], in.dq[3 * leg + 1], in.dq[3 * leg + 2]);
    Eigen::Vector3d p_B, p_B_contact;
    Eigen::Matrix3d J_B, J_B_contact;
    model::LegKinematicsBody(model_, leg, q_leg, &p_B, &J_B);
    model::LegContactPointBody(model_, leg, q_leg, n_B, &p_B_contact, &J_B_contact);
    legs_.p_B_foot[leg] = p_B;
    legs_.v_B_foot[leg] = orient.omega_B.cross(p_B_contact) + J_B_contact * dq_leg;
    v_B_centre_[leg] = orient.omega_B.cross(p_B) + J_B * dq_leg;
    legs_.trust[leg] = trust[leg];
  }

  EstimateStatus status = EstimateStatus::kOk;
  if (!started_) {
    const Eigen::Vector3d p0 = filter_.InitialPosition(Eigen::Vector3d::Zero(), orient.R_WB, legs_);
    filter_.Initialize(p0, orient.R_WB, legs_);
    started_ = true;
    status = EstimateStatus::kInitializing;
  } else {
    double dt = in.stamp_ns > last_stamp_ns_ ? static_cast<double>(in.stamp_ns - last_stamp_ns_) * 1e-9
                                             : config_.tick_s;
    if (dt > 0.1) dt = config_.tick_s;  // a pause or restart: do not integrate the gap
    if (!filter_.Step(dt, orient.accel_W, orient.R_WB, legs_)) ++counters_.filter_failures;
  }
  last_stamp_ns_ = in.stamp_ns;

  BodyEstimate& e = *out;
  e.tick = in.tick;
  e.stamp_ns = in.stamp_ns;
  e.position_W = filter_.position();
  e.velocity_W = filter_.velocity();
  e.q_WB = orient.q_WB;
  e.omega_W = orient.omega_W;
  e.omega_B = orient.omega_B;
  const Eigen::Vector3d n = plane_fit_.plane().normal;
  for (int leg = 0; leg < 4; ++leg) {
    e.foot_position_W[leg] = e.position_W + orient.R_WB * legs_.p_B_foot[leg];
    e.foot_velocity_W[leg] = e.velocity_W + orient.R_WB * v_B_centre_[leg];
    e.contact[leg] = trust[leg];
    if (trust[leg] >= config_.stance_trust_threshold) {
      plane_fit_.AddStancePoint(leg, e.foot_position_W[leg] - model_.foot_radius_m * n);
    }
  }
  e.terrain = plane_fit_.Fit();
  e.status = status;
  last_ = e;
}

}  // namespace tvmpc::estimator
