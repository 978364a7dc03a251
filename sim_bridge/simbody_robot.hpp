#pragma once
// Internal to sim_bridge: the Simbody multibody model of the robot built from the URDF (urdfdom).
// The trunk is a Free mobilizer, every revolute joint a Pin whose rotation axis is the URDF axis; links
// joined by fixed joints are merged into one rigid body (masses, CoMs and inertias combined). Collision
// spheres become contact spheres; collision boxes become 8 corner spheres; a knee sphere is added at the
// origin of every knee (shank) body. Includes Simbody: compile with tvmpc_uses_simbody().
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "SimTKsimbody.h"

#include "sim_bridge/motor_model.hpp"

namespace tvmpc::sim {

struct ContactSphere {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 center_B;  // centre in the body frame [m]
  double radius_m = 0.0;
  int foot = -1;         // leg index 0..3 (FR, FL, HR, HL) for the foot spheres, -1 otherwise
  std::string name;
};

struct SimbodyRobot {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free trunk;
  std::array<SimTK::MobilizedBody::Pin, kNumJoints> joints;  // FR, FL, HR, HL x (ab/ad, hip, knee)
  std::array<std::string, kNumJoints> joint_names;
  std::array<SimTK::MobilizedBody::Pin, kNumJoints> rotors;  // empty handles when rotors are off
  std::array<double, kNumJoints> gear_ratio{};
  // Parent body and inboard frame F (z = joint axis) of each joint, where its rotor is mounted.
  std::array<std::pair<SimTK::MobilizedBodyIndex, SimTK::Transform>, kNumJoints> joint_frames;
  Eigen::Matrix<double, kNumJoints, 1> joint_damping_nm_s_rad;  // URDF <dynamics damping>
  Eigen::Matrix<double, kNumJoints, 1> joint_friction_nm;       // URDF <dynamics friction>
  std::vector<ContactSphere> spheres;
  std::array<int, 4> foot_sphere{{-1, -1, -1, -1}};  // index into spheres
  double total_mass_kg = 0.0;
  std::vector<std::string> warnings;  // URDF values the builder had to adjust (logged by the bridge)
};

// Adds a rotor body per joint on the joint's parent body, spinning about the joint axis, tied to the
// joint by q_rotor = gear_ratio * q_joint (Constraint::CoordinateCoupler).
void AddRotors(const Eigen::Vector3d& gear_ratio, double spin_inertia, double transverse_inertia,
               SimbodyRobot* robot);

// Builds the model from `urdf_path`. Throws std::runtime_error naming the file and the element when the
// URDF is not a four-legged (FR, FL, HR, HL) ab/ad-hip-knee robot with a sphere foot per leg, or when a
// mass/inertia is invalid. Gravity is not added here.
std::unique_ptr<SimbodyRobot> BuildSimbodyRobot(const std::string& urdf_path, double knee_radius_m,
                                                double box_corner_radius_m);

}  // namespace tvmpc::sim
