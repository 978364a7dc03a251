#pragma once
// The whole-body controller of one tick: rigid-body dynamics at (q, v), KinWBC task priority
// (joint position/velocity targets, commanded accelerations), then the WBIC QP (reaction forces,
// floating-base corrections, joint torques). docs/wbc.md.
//
//   WholeBodyController wbc(model, settings);     // setup: allocates everything once
//   wbc.Step(q, v, command, &output);             // per tick: no allocation, no throw
// q (19) / v (18) in the layout of common/model/coordinates.hpp. On a non-kOk status the joint
// targets hold the measured joints and the torques are zero; the caller maps it to a safe mode.
#include "common/model/dynamics.hpp"
#include "common/model/robot_data.hpp"
#include "common/model/robot_model.hpp"
#include "common/wbc/kin_wbc.hpp"
#include "common/wbc/wbc_types.hpp"
#include "common/wbc/wbic.hpp"

namespace tvmpc::wbc {

class WholeBodyController {
 public:
  // Keeps a reference to `model` (must outlive the controller).
  WholeBodyController(const model::RobotModel& model, const WbcSettings& settings);

  WbcStatus Step(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                 const WbcCommand& command, WbcOutput* output);

  const WbcSettings& settings() const { return settings_; }
  // Results of the last Step, for diagnostics and tests.
  const model::RobotData& data() const { return data_; }
  const TaskStack& task_stack() const { return stack_; }
  const TaskPriorityResult& task_result() const { return task_result_; }
  const SpaceMatrix& inverse_mass_matrix() const { return A_inv_; }
  const Wbic& wbic() const { return wbic_; }

 private:
  const model::RobotModel& model_;
  WbcSettings settings_;
  model::RobotData data_;
  model::ConfigVector q_;
  model::VelocityVector v_;
  SpaceMatrix A_inv_;
  Eigen::LLT<SpaceMatrix> llt_;
  TaskStack stack_;
  KinWbcWorkspace kin_ws_;
  TaskPriorityResult task_result_;
  Wbic wbic_;
  WbicResult wbic_result_;
  std::array<model::FootJacobian, kNumLegs> contact_J_{};  // where the reaction forces act (ContactPointJacobian)
};

}  // namespace tvmpc::wbc
