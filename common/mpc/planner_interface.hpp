#pragma once
// The interface every body planner implements (the time-varying MPC of the paper and the convex-MPC baseline), so
// the planner service can swap them by config. Written by the lead as the contract between common/gait (schedule,
// footholds, plane rotations), the reference heuristics and the MPC solvers; extend compatibly.
//
// State convention (paper eq. 11): x = [r (3, world), ṙ (3, world), L2 (3, angular momentum about the WORLD origin),
// q (4, w x y z, body→world)], 13 numbers. Input: 4 world-frame foot forces (FR, FL, HR, HL), 12 numbers.
#include <array>
#include <cstdint>

#include <Eigen/Dense>

namespace tvmpc::mpc {

inline constexpr int kMaxHorizon = 160;  // the published MpcPlan_ carries at most its first 40 steps
inline constexpr int kStateSize = 13;
inline constexpr int kInputSize = 12;
inline constexpr int kNumLegs = 4;

using State = Eigen::Matrix<double, kStateSize, 1>;
using Input = Eigen::Matrix<double, kInputSize, 1>;

// What the gait scheduler and footstep planner give the MPC for each horizon step n = 0..horizon-1.
struct HorizonSchedule {
  int horizon = 0;   // N, 2..kMaxHorizon
  double dt_s = 0;   // MPC step
  std::array<std::array<bool, kNumLegs>, kMaxHorizon> in_contact{};
  std::array<std::array<Eigen::Vector3d, kNumLegs>, kMaxHorizon> foot_position_world{};  // r_pi at step n
  // R_pl: columns = the plane's two tangent axes and its normal, in world coordinates (paper eq. 16).
  std::array<std::array<Eigen::Matrix3d, kNumLegs>, kMaxHorizon> plane_rotation{};
  std::array<std::array<double, kNumLegs>, kMaxHorizon> mu{};
  std::array<std::array<double, kNumLegs>, kMaxHorizon> fz_max_n{};
};

// Current measured body state (from BodyState_).
struct MeasuredState {
  Eigen::Vector3d position_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body → world
  Eigen::Vector3d omega_world = Eigen::Vector3d::Zero();
};

struct PlannerInput {
  MeasuredState measured;
  HorizonSchedule schedule;
  // Heuristic reference x*_H at steps 0..horizon (paper eq. 30–38), used for the tail of the iteration (eq. 19),
  // at a restart, and as the tracking reference of the baseline.
  std::array<State, kMaxHorizon + 1> heuristic{};
  bool restart = false;  // restart the iteration from the heuristic (the leap trigger, a gait change…)
};

enum class PlannerStatus : std::uint8_t { kOk, kQpFailed, kInvalidInput };

struct PlannerOutput {
  int horizon = 0;
  std::array<Input, kMaxHorizon> forces{};          // planned world-frame foot forces per step
  std::array<State, kMaxHorizon + 1> predicted{};  // predicted states, predicted[0] = measured
  PlannerStatus status = PlannerStatus::kInvalidInput;
  int qp_iterations = 0;
  double solve_time_us = 0;  // whole update: linearize, discretize, condense, solve
};

class Planner {
 public:
  virtual ~Planner() = default;
  // One MPC update. No allocation, no throw: failures come back in status.
  virtual PlannerStatus Update(const PlannerInput& input, PlannerOutput* output) = 0;
  virtual const char* name() const = 0;
};

}  // namespace tvmpc::mpc
