#pragma once
// The const rigid-body description of the quadruped, loaded once from a URDF (urdfdom) and
// validated. Algorithms over it live in leg_kinematics.hpp and dynamics.hpp; per-call scratch
// lives in RobotData (robot_data.hpp). Frames and coordinates: docs/model.md.

#include <array>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace tvmpc::model {

inline constexpr int kNumLegs = 4;
inline constexpr int kJointsPerLeg = 3;
inline constexpr int kNumJoints = kNumLegs * kJointsPerLeg;  // 12
inline constexpr int kNumBodies = 1 + kNumJoints;            // trunk + 3 links per leg
inline constexpr int kNq = 7 + kNumJoints;                   // 19 configuration coordinates
inline constexpr int kNv = 6 + kNumJoints;                   // 18 velocity coordinates (DoF)

// Leg order everywhere (MIT's): 0 FR, 1 FL, 2 HR, 3 HL. Joint order per leg: ab/ad, hip, knee.
enum class Leg { kFR = 0, kFL = 1, kHR = 2, kHL = 3 };
inline constexpr std::array<const char*, kNumLegs> kLegNames = {"FR", "FL", "HR", "HL"};

// Thrown by the loader: the message names the file, the URDF element and what was expected.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Mass properties of one rigid body, in its link frame.
struct RigidBodyInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();             // CoM in the link frame [m]
  Eigen::Matrix3d inertia_com_kgm2 = Eigen::Matrix3d::Zero();  // about the CoM, link axes
};

// A revolute joint and the link it moves (the URDF joint frame is the child link frame).
struct JointModel {
  std::string name;        // e.g. "FL_hip_joint"
  std::string child_link;  // e.g. "FL_thigh"
  int parent_body = -1;    // body index of the parent link (0 = trunk)
  Eigen::Matrix3d R_parent_joint = Eigen::Matrix3d::Identity();  // joint frame in parent link
  Eigen::Vector3d p_parent_joint = Eigen::Vector3d::Zero();      // joint origin in parent [m]
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit rotation axis in the joint frame
  double lower_rad = 0.0;
  double upper_rad = 0.0;
  double effort_limit_nm = 0.0;
  double velocity_limit_rad_s = 0.0;
  double damping_nms_per_rad = 0.0;  // viscous, from <dynamics damping>
  double friction_nm = 0.0;          // dry (Coulomb), from <dynamics friction>
  double armature_kgm2 = 0.0;        // reflected rotor inertia added to M (RobotModelOptions)
};

// Dimensions of one leg in the form of the closed-form kinematics of docs/model.md (MIT's
// l1..l4), derived from the URDF. `closed_form_exact` is true when the URDF leg has exactly that
// shape (ab/ad axis +x, hip/knee axes -y, offsets only where the closed form has them, no joint
// frame rotations); the closed-form functions are only meaningful then.
struct LegGeometry {
  double l1_m = 0.0;       // ab/ad -> hip pitch offset along y (unsigned)
  double l2_m = 0.0;       // thigh length (hip -> knee, along -z)
  double l3_m = 0.0;       // shank length (knee -> foot point, along -z)
  double l4_m = 0.0;       // knee -> foot lateral offset along y (unsigned, outward)
  double side_sign = 1.0;  // +1 left legs, -1 right legs
  bool closed_form_exact = false;
};

struct LegModel {
  std::array<int, kJointsPerLeg> bodies{};  // body indices of ab/ad, thigh, shank
  // Hip frame H: fixed to the trunk at the ab/ad joint origin, axes of that joint frame.
  Eigen::Matrix3d R_trunk_hip = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_trunk_hip = Eigen::Vector3d::Zero();  // [m]
  // Foot point = centre of the contact sphere, in the shank frame [m].
  Eigen::Vector3d p_shank_foot = Eigen::Vector3d::Zero();
  std::string foot_link;  // e.g. "FL_foot"
  LegGeometry geometry;
};

// Options applied on load (not representable in URDF).
struct RobotModelOptions {
  // Reflected rotor inertia gr^2 * I_rotor added to the diagonal of the mass matrix, per joint
  // type (ab/ad, hip, knee) [kg m^2]. Zero by default: the simulator (same URDF) has no rotors.
  std::array<double, kJointsPerLeg> joint_armature_kgm2 = {0.0, 0.0, 0.0};
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);  // [m/s^2]
};

// Mini Cheetah reflected rotor inertia: gear ratio^2 * rotor spin inertia (63e-6 kg m^2), gear
// ratios 6 / 6 / 9.33 (docs/model.md). Pass as RobotModelOptions::joint_armature_kgm2.
inline constexpr std::array<double, kJointsPerLeg> kMiniCheetahRotorArmatureKgm2 = {
    36.0 * 63e-6, 36.0 * 63e-6, 9.33 * 9.33 * 63e-6};

// The const model. Body 0 is the trunk (floating); body 1 + 3*leg + k is joint k of `leg`
// (k = 0 ab/ad, 1 hip, 2 knee), and joint index = body index - 1.
struct RobotModel {
  std::string source;  // file the model came from (or the name given for a string)
  std::string trunk_link = "trunk";
  std::array<RigidBodyInertia, kNumBodies> bodies;  // a fixed-jointed foot inertial is merged
  std::array<JointModel, kNumJoints> joints;        // joints[b - 1] moves body b
  std::array<LegModel, kNumLegs> legs;
  double foot_radius_m = 0.0;  // contact sphere radius (same for all feet)
  double total_mass_kg = 0.0;
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, 0.0, -9.81);
};

inline constexpr int BodyIndex(int leg, int k) { return 1 + kJointsPerLeg * leg + k; }
inline constexpr int JointIndex(int leg, int k) { return kJointsPerLeg * leg + k; }

// Loads and validates a quadruped URDF: root link `trunk`; per leg L in FR, FL, HR, HL revolute
// joints L_abad_joint (trunk -> L_abad, axis +-x), L_hip_joint (L_abad -> L_thigh, axis +-y),
// L_knee_joint (L_thigh -> L_shank, axis +-y), each with <limit> and <dynamics>; a fixed joint
// L_shank -> L_foot whose link has a sphere collision (the foot point is its centre). Every
// moving link needs mass > 0 and a positive-definite inertia satisfying the triangle
// inequality; no other links or joints are allowed. Throws ModelError naming file and element.
RobotModel LoadRobotModel(const std::string& urdf_path, const RobotModelOptions& options = {});
// Same from URDF text; `source_name` is used in error messages.
RobotModel LoadRobotModelFromString(const std::string& urdf_xml, const std::string& source_name,
                                    const RobotModelOptions& options = {});

}  // namespace tvmpc::model
