#pragma once
// KinWBC: strict task priority by iterative null-space projection (MIT's KinWBC, docs/wbc.md).
// Priority: stance-foot contacts (fixed feet), then trunk orientation, trunk position, swing feet.
//
// For task i with Jacobian J_i and the null-space projector N_{i-1} of all higher tasks:
//   Jpre_i = J_i N_{i-1}
//   position  dq_i   = dq_{i-1}   + Jpre_i^+ (e_i      - J_i dq_{i-1})          plain pseudo-inverse
//   velocity  qd_i   = qd_{i-1}   + Jpre_i^+ (xd_des_i - J_i qd_{i-1})         plain pseudo-inverse
//   accel.    qdd_i  = qdd_{i-1}  + Jbar_i   (xdd_cmd_i - Jdot_i v - J_i qdd_{i-1})
//             with Jbar the dynamically consistent inverse (A^-1 weighted), and
//   N_i = N_{i-1} - Jpre_i^+ Jpre_i (plain),  Nbar_i = Nbar_{i-1} (I - Jbar_i Jpre_i) (dyn. consistent).
// The contact task enters only through its null space (no position/velocity correction of a
// foot in contact) and the acceleration qdd_0 = Jcbar (-Jcdot v).
// Never allocates (fixed-capacity matrices), never throws.
#include <array>

#include "common/model/robot_data.hpp"
#include "common/wbc/pseudo_inverse.hpp"
#include "common/wbc/wbc_types.hpp"

namespace tvmpc::wbc {

inline constexpr int kMaxTasks = 2 + kNumLegs;  // orientation, position, up to 4 swing feet

// One 3-D task in velocity coordinates: x_dot = J v.
struct Task {
  Eigen::Matrix<double, 3, kNv> J = Eigen::Matrix<double, 3, kNv>::Zero();
  Eigen::Vector3d jdot_v = Eigen::Vector3d::Zero();            // Jdot v
  Eigen::Vector3d error = Eigen::Vector3d::Zero();             // position error (desired - actual)
  Eigen::Vector3d velocity_des = Eigen::Vector3d::Zero();      // desired x_dot
  Eigen::Vector3d acceleration_cmd = Eigen::Vector3d::Zero();  // xdd_des + Kp e + Kd (xd_des - xd)
};

struct TaskStack {
  int num_contact_rows = 0;     // 3 per stance foot
  TaskMatrix contact_J;         // stacked stance-foot Jacobians (num_contact_rows x 18)
  TaskVector contact_jdot_v;    // stacked Jdot v
  int num_tasks = 0;
  std::array<Task, kMaxTasks> tasks;  // highest priority first
};

struct TaskPriorityResult {
  model::VelocityVector delta_q = model::VelocityVector::Zero();  // position correction (layout of v)
  model::VelocityVector qdot = model::VelocityVector::Zero();
  model::VelocityVector qddot = model::VelocityVector::Zero();
};

struct KinWbcWorkspace {
  PinvWorkspace pinv;
  TaskMatrix J_pre;
  TaskInverse J_pre_pinv;
  TaskInverse J_pre_bar;
  SpaceMatrix N;      // plain null-space projector
  SpaceMatrix N_bar;  // dynamically consistent projector
  SpaceMatrix scratch;
  TaskMatrix J_task;
  TaskVector residual;
};

// Runs the stack. A_inv = M^-1. `num_tasks_used` < 0 uses every task; otherwise only the first
// `num_tasks_used` (tests compare truncated stacks).
void SolveTaskPriority(const TaskStack& stack, const SpaceMatrix& A_inv, double tolerance, KinWbcWorkspace& ws,
                       TaskPriorityResult* out, int num_tasks_used = -1);

// Body-frame rotation vector of R_cur^T R_des (log map of q_cur^-1 q_des, shortest way).
Eigen::Vector3d OrientationErrorBody(const Eigen::Quaterniond& q_cur, const Eigen::Quaterniond& q_des);

// Builds the stack from the model results in `data` (ComputeDynamics already run at q, v),
// the command and the gains: contacts of stance legs, orientation (omega_B rows), trunk
// position (v_W_base rows), swing feet (world foot Jacobians).
void BuildTaskStack(const model::RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& v, const WbcCommand& command,
                    const WbcSettings& settings, TaskStack* stack);

}  // namespace tvmpc::wbc
