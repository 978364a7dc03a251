#pragma once
// Shared helpers of the WBC unit tests: the project URDF and seeded random robot states.
#include <random>
#include <string>

#include "common/model/robot_model.hpp"
#include "common/wbc/wbc_types.hpp"

namespace tvmpc::wbc::testing {

// configs/robot/mini_cheetah.urdf of this source tree (rotor armature on, as the controller uses it).
const model::RobotModel& TestModel();

// Random trunk pose (any orientation within max_tilt_rad of upright, any yaw), joints around
// the stand pose within +-joint_spread_rad, velocities within +-velocity_scale.
void RandomState(std::mt19937& rng, double max_tilt_rad, double joint_spread_rad, double velocity_scale,
                 model::ConfigVector* q, model::VelocityVector* v);

// A random rotation whose third column is tilted from +z by at most max_tilt_rad.
Eigen::Matrix3d RandomPlane(std::mt19937& rng, double max_tilt_rad);

}  // namespace tvmpc::wbc::testing
