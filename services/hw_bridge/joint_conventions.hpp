#pragma once
// Robot <-> SPIne board joint conventions (per leg, per joint type) and the conversion of whole
// commands and measurements to and from the two board frames.
//
// Every joint maps with a scale s (±1 for ab/ad and hip, ±0.6429 for the knee belt drive) and an
// offset o:
//   q_board = q / s + o,  qd_board = qd / s,  tau_board = tau · s,  kp_board = kp · s²,  kd_board =
//   kd · s²
// so that the board's PD law in board units produces exactly the robot-side PD torque (power is
// conserved: tau · qd = tau_board · qd_board). Inverse: q = (q_board − o) · s, qd = qd_board · s.
#include <array>

#include "services/hw_bridge/joint_types.hpp"
#include "services/hw_bridge/spine_frames.hpp"

namespace tvmpc::hw {

struct JointConventions {
  std::array<double, kNumLegs> abad_sign{-1.0, -1.0, 1.0, 1.0};
  std::array<double, kNumLegs> hip_sign{-1.0, 1.0, -1.0, 1.0};
  std::array<double, kNumLegs> hip_offset_rad{1.5707963267948966, -1.5707963267948966,
                                              -1.5707963267948966, 1.5707963267948966};
  std::array<double, kNumLegs> knee_scale{-0.6429, 0.6429, -0.6429, 0.6429};
  std::array<double, kNumLegs> knee_offset_rad{4.35, 4.35, 4.35, 4.35};
  // Robot-side torque limits per joint type [N·m] (ab/ad, hip, knee); the total PD+feed-forward
  // torque of a joint cannot be capped here (the board computes it), so this caps tau_ff and the
  // safety layer caps gains.
  JointTypeVector torque_limit_nm{17.0, 17.0, 26.0};

  double Scale(int leg, int joint_type) const;
  double Offset(int leg, int joint_type) const;
};

// Fill the command frame of `board` (0 or 1) from robot-side commands. tau_ff is clamped to the
// torque limit. Flags: kSpineFlagEnable for each enabled leg of the board. Never allocates or
// throws.
void ToBoardCommand(const JointConventions& conventions, const JointCommands& commands, int board,
                    SpineCommand* out);

// Robot-side q and qd of the two legs of `board` from its data frame (other joints untouched).
void FromBoardData(const JointConventions& conventions, const SpineData& data, int board,
                   JointMeasurements* out);

// Inverse direction, used by the emulated boards and the round-trip tests: robot-side commands
// decoded from a command frame, and a data frame encoded from robot-side measurements.
void FromBoardCommand(const JointConventions& conventions, const SpineCommand& command, int board,
                      JointCommands* out);
void ToBoardData(const JointConventions& conventions, const JointMeasurements& measurements,
                 int board, SpineData* out);

}  // namespace tvmpc::hw
