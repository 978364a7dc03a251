#include "common/wbc/whole_body_controller.hpp"

#include <cmath>

#include <Eigen/Cholesky>

namespace tvmpc::wbc {

const char* ToString(WbcStatus status) {
  switch (status) {
    case WbcStatus::kOk: return "ok";
    case WbcStatus::kModelFailed: return "model_failed";
    case WbcStatus::kQpFailed: return "qp_failed";
    case WbcStatus::kNonFinite: return "non_finite";
  }
  return "invalid";
}

WholeBodyController::WholeBodyController(const model::RobotModel& model, const WbcSettings& settings)
    : model_(model), settings_(settings), data_(model) {
  q_.setZero();
  v_.setZero();
  A_inv_.setIdentity();
}

namespace {
bool CommandFinite(const WbcCommand& c) {
  bool ok = c.body_position_W.allFinite() && c.body_velocity_W.allFinite() && c.body_acceleration_W.allFinite() &&
            c.body_orientation.coeffs().allFinite() && c.body_omega_W.allFinite() && c.body_alpha_W.allFinite() &&
            std::isfinite(c.weight_floating_base);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    ok = ok && c.force_W[l].allFinite() && c.plane_rotation[l].allFinite() && std::isfinite(c.mu[l]) &&
         c.foot_position_W[l].allFinite() && c.foot_velocity_W[l].allFinite() && c.foot_acceleration_W[l].allFinite();
  }
  return ok;
}
}  // namespace

WbcStatus WholeBodyController::Step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Eigen::Ref<const Eigen::VectorXd>& v, const WbcCommand& command,
                                    WbcOutput* out) {
  out->qp_iterations = 0;
  out->tau_ff.setZero();
  for (auto& f : out->force_W) f.setZero();
  if (q.size() != kNq || v.size() != kNv) return out->status = WbcStatus::kModelFailed;
  out->q_cmd = q.tail<kNumJoints>();
  out->qd_cmd.setZero();
  out->qdd.setZero();
  if (!q.allFinite() || !v.allFinite() || !CommandFinite(command)) return out->status = WbcStatus::kNonFinite;
  q_ = q;
  v_ = v;
  if (model::ComputeDynamics(model_, data_, q_, v_) != model::ModelStatus::kOk) {
    return out->status = WbcStatus::kModelFailed;
  }
  llt_.compute(data_.M);
  if (llt_.info() != Eigen::Success) return out->status = WbcStatus::kModelFailed;
  A_inv_.setIdentity();
  llt_.solveInPlace(A_inv_);

  BuildTaskStack(data_, q_, v_, command, settings_, &stack_);
  SolveTaskPriority(stack_, A_inv_, settings_.pinv_tolerance, kin_ws_, &task_result_);

  // Reaction forces act at the contact points, one foot radius below the sphere centres along each foot's plane normal
  // (only stance legs carry one; the WBIC reads no other).
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    if (command.stance[l]) model::ContactPointJacobian(model_, data_, leg, command.plane_rotation[l].col(2), &contact_J_[l]);
  }
  const qp::Status qp_status =
      wbic_.Solve(data_, task_result_.qddot, command, settings_, &wbic_result_, &contact_J_);
  out->qp_iterations = wbic_result_.iterations;
  const Vector12d q_cmd = q_.tail<kNumJoints>() + task_result_.delta_q.tail<kNumJoints>();
  const Vector12d qd_cmd = task_result_.qdot.tail<kNumJoints>();
  if (!q_cmd.allFinite() || !qd_cmd.allFinite() || !wbic_result_.tau.allFinite() || !wbic_result_.qdd.allFinite()) {
    return out->status = WbcStatus::kNonFinite;
  }
  out->q_cmd = q_cmd;
  out->qd_cmd = qd_cmd;
  out->tau_ff = wbic_result_.tau;
  out->qdd = wbic_result_.qdd;
  out->force_W = wbic_result_.force_W;
  return out->status = qp_status == qp::Status::kOptimal ? WbcStatus::kOk : WbcStatus::kQpFailed;
}

}  // namespace tvmpc::wbc
