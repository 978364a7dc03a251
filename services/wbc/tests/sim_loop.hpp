#pragma once
// In-process closed loop for the WBC tests: the Simbody simulator core (sim_bridge/SimCore) in
// lockstep with WbcCore, tick by tick, with the trunk state taken from the simulator's ground
// truth (standing in for the state estimator) and the joints from its LowState.
#include <memory>
#include <string>

#include "services/wbc/tests/core_test_support.hpp"
#include "services/wbc/wbc_core.hpp"
#include "sim_bridge/sim_core.hpp"

namespace tvmpc::wbc_service::testing {

std::string SourcePath(const std::string& relative);

class SimLoop {
 public:
  explicit SimLoop(const WbcConfig& config);
  // One lockstep tick: sense, WbcCore::Step (with the given plan/command if any), sim step.
  void Tick(const PlanData* plan = nullptr, const HighCommandInput* command = nullptr);
  // Sends a mode request (with the current height/roll/pitch targets) on the next tick.
  void Command(ControlMode mode, double height_m = 0.0, double roll_rad = 0.0, double pitch_rad = 0.0);
  void Run(double seconds);

  sim::SimCore& sim() { return *sim_; }
  WbcCore& core() { return core_; }
  const WbcCore& core() const { return core_; }
  const WbcOutputs& last_output() const { return out_; }
  const sim::GroundTruthOutput& truth() const { return truth_; }
  // A constant all-stance plan at the current trunk state with gravity-compensating forces
  // (a stand-in planner), for tick `tick`.
  PlanData ConstantStancePlan(uint64_t tick, const Eigen::Vector3d& position_W, const Eigen::Quaterniond& q) const;

 private:
  std::unique_ptr<sim::SimCore> sim_;
  WbcCore core_;
  WbcOutputs out_;
  sim::GroundTruthOutput truth_;
  sim::LowStateOutput low_state_;
  HighCommandInput pending_;
  bool has_pending_ = false;
  uint64_t sequence_ = 0;
};

}  // namespace tvmpc::wbc_service::testing
