#include "common/wbc/kin_wbc.hpp"

#include <algorithm>
#include <cmath>

namespace tvmpc::wbc {

void SolveTaskPriority(const TaskStack& stack, const SpaceMatrix& A_inv, double tolerance, KinWbcWorkspace& ws,
                       TaskPriorityResult* out, int num_tasks_used) {
  out->delta_q.setZero();
  out->qdot.setZero();
  out->qddot.setZero();
  ws.N.setIdentity();
  ws.N_bar.setIdentity();
  const int nc = stack.num_contact_rows;
  if (nc > 0) {
    ws.J_task = stack.contact_J.topRows(nc);
    PseudoInverse(ws.J_task, tolerance, ws.pinv, &ws.J_pre_pinv);
    ws.N.noalias() -= ws.J_pre_pinv * ws.J_task;
    DynamicallyConsistentInverse(ws.J_task, A_inv, tolerance, ws.pinv, &ws.J_pre_bar);
    out->qddot.noalias() = -(ws.J_pre_bar * stack.contact_jdot_v.head(nc));
    ws.N_bar.noalias() -= ws.J_pre_bar * ws.J_task;
  }
  const int count = num_tasks_used < 0 ? stack.num_tasks : std::min(num_tasks_used, stack.num_tasks);
  for (int i = 0; i < count; ++i) {
    const Task& task = stack.tasks[static_cast<size_t>(i)];
    ws.J_task = task.J;
    // Position and velocity: plain pseudo-inverse of J N.
    ws.J_pre.resize(3, kNv);
    ws.J_pre.noalias() = task.J * ws.N;
    PseudoInverse(ws.J_pre, tolerance, ws.pinv, &ws.J_pre_pinv);
    ws.residual.resize(3);
    ws.residual.noalias() = task.error - task.J * out->delta_q;
    out->delta_q.noalias() += ws.J_pre_pinv * ws.residual;
    ws.residual.noalias() = task.velocity_des - task.J * out->qdot;
    out->qdot.noalias() += ws.J_pre_pinv * ws.residual;
    ws.N.noalias() -= ws.J_pre_pinv * ws.J_pre;
    // Acceleration: dynamically consistent inverse of J Nbar.
    ws.J_pre.noalias() = task.J * ws.N_bar;
    DynamicallyConsistentInverse(ws.J_pre, A_inv, tolerance, ws.pinv, &ws.J_pre_bar);
    ws.residual.noalias() = task.acceleration_cmd - task.jdot_v - task.J * out->qddot;
    out->qddot.noalias() += ws.J_pre_bar * ws.residual;
    ws.scratch.noalias() = ws.N_bar * ws.J_pre_bar * ws.J_pre;
    ws.N_bar -= ws.scratch;
  }
}

Eigen::Vector3d OrientationErrorBody(const Eigen::Quaterniond& q_cur, const Eigen::Quaterniond& q_des) {
  Eigen::Quaterniond err = q_cur.conjugate() * q_des;
  if (err.w() < 0.0) err.coeffs() = -err.coeffs();
  const Eigen::Vector3d vec = err.vec();
  const double s = vec.norm();
  if (s < 1e-12) return 2.0 * vec;  // small-angle limit of the log map
  return (2.0 * std::atan2(s, err.w()) / s) * vec;
}

void BuildTaskStack(const model::RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, const WbcCommand& command,
                    const WbcSettings& settings, TaskStack* stack) {
  int rows = 0;
  stack->contact_J.resize(kMaxContactRows, kNv);
  stack->contact_jdot_v.resize(kMaxContactRows);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!command.stance[static_cast<size_t>(leg)]) continue;
    stack->contact_J.middleRows(rows, 3) = data.J_W_foot[static_cast<size_t>(leg)];
    stack->contact_jdot_v.segment(rows, 3) = data.Jdot_v_W_foot[static_cast<size_t>(leg)];
    rows += 3;
  }
  stack->num_contact_rows = rows;
  const Eigen::Matrix3d& R_WB = data.R_W_body[0];
  const Eigen::Quaterniond q_cur(q(model::kQBaseQuaternion), q(model::kQBaseQuaternion + 1),
                                 q(model::kQBaseQuaternion + 2), q(model::kQBaseQuaternion + 3));
  int n = 0;
  {  // trunk orientation, in omega_B coordinates
    Task& t = stack->tasks[static_cast<size_t>(n++)];
    t.J.setZero();
    t.J.block<3, 3>(0, model::kVBaseAngular).setIdentity();
    t.jdot_v.setZero();
    t.error = OrientationErrorBody(q_cur.normalized(), command.body_orientation.normalized());
    t.velocity_des = R_WB.transpose() * command.body_omega_W;
    const Eigen::Vector3d omega_B = v.segment<3>(model::kVBaseAngular);
    t.acceleration_cmd = R_WB.transpose() * command.body_alpha_W +
                         settings.body_orientation.kp.cwiseProduct(t.error) +
                         settings.body_orientation.kd.cwiseProduct(t.velocity_des - omega_B);
  }
  {  // trunk position, in v_W_base coordinates
    Task& t = stack->tasks[static_cast<size_t>(n++)];
    t.J.setZero();
    t.J.block<3, 3>(0, model::kVBaseLinear).setIdentity();
    t.jdot_v.setZero();
    t.error = command.body_position_W - q.segment<3>(model::kQBasePosition);
    t.velocity_des = command.body_velocity_W;
    t.acceleration_cmd = command.body_acceleration_W + settings.body_position.kp.cwiseProduct(t.error) +
                         settings.body_position.kd.cwiseProduct(t.velocity_des - v.segment<3>(model::kVBaseLinear));
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    if (command.stance[l]) continue;
    Task& t = stack->tasks[static_cast<size_t>(n++)];
    t.J = data.J_W_foot[l];
    t.jdot_v = data.Jdot_v_W_foot[l];
    t.error = command.foot_position_W[l] - data.p_W_foot[l];
    t.velocity_des = command.foot_velocity_W[l];
    t.acceleration_cmd = command.foot_acceleration_W[l] + settings.foot.kp.cwiseProduct(t.error) +
                         settings.foot.kd.cwiseProduct(t.velocity_des - data.v_W_foot[l]);
  }
  stack->num_tasks = n;
}

}  // namespace tvmpc::wbc
