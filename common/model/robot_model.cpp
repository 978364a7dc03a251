#include "common/model/robot_model.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace tvmpc::model {
namespace {

constexpr double kAxisTolerance = 1e-9;    // |axis . expected| must be within this of 1
constexpr double kExactTolerance = 1e-12;  // closed-form shape check

// Collects urdfdom's console_bridge warnings and errors while it parses, so that a rejected
// file yields a ModelError carrying urdfdom's own reason (which names the element). Restores
// the previous handler on destruction. Setup-time only (console_bridge's handler is global).
class UrdfdomLogCapture : public console_bridge::OutputHandler {
 public:
  UrdfdomLogCapture() : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(this);
  }
  ~UrdfdomLogCapture() override { console_bridge::useOutputHandler(previous_); }
  UrdfdomLogCapture(const UrdfdomLogCapture&) = delete;
  UrdfdomLogCapture& operator=(const UrdfdomLogCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/,
           int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!messages_.empty()) messages_ += "; ";
    messages_ += text;
  }
  const std::string& messages() const { return messages_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::string messages_;
};

[[noreturn]] void Fail(const std::string& source, const std::string& element,
                       const std::string& problem) {
  throw ModelError(source + ": " + element + ": " + problem);
}

std::string Num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

Eigen::Vector3d ToEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Matrix3d ToEigen(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
}

// Reads and validates a link's <inertial> into its link frame.
RigidBodyInertia ReadInertia(const std::string& source, const urdf::Link& link) {
  const std::string element = "link '" + link.name + "' <inertial>";
  if (!link.inertial) Fail(source, "link '" + link.name + "'", "missing <inertial>");
  const urdf::Inertial& in = *link.inertial;
  RigidBodyInertia body;
  body.mass_kg = in.mass;
  if (!std::isfinite(in.mass) || in.mass <= 0.0) {
    Fail(source, element, "mass must be > 0 kg (got " + Num(in.mass) + ")");
  }
  Eigen::Matrix3d inertia;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!inertia.allFinite()) Fail(source, element, "inertia has non-finite entries");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending
  if (ev(0) <= 0.0) {
    Fail(source, element,
         "inertia must be positive definite (smallest eigenvalue " + Num(ev(0)) + " kg m^2)");
  }
  if (ev(0) + ev(1) < ev(2) * (1.0 - 1e-9)) {
    Fail(source, element,
         "principal moments violate the triangle inequality (" + Num(ev(0)) + " + " + Num(ev(1)) +
             " < " + Num(ev(2)) + ")");
  }
  const Eigen::Matrix3d R = ToEigen(in.origin.rotation);
  body.com_m = ToEigen(in.origin.position);
  body.inertia_com_kgm2 = R * inertia * R.transpose();
  if (!body.com_m.allFinite()) Fail(source, element, "origin has non-finite entries");
  return body;
}

// Rigid union of two bodies expressed in the same frame.
RigidBodyInertia Merge(const RigidBodyInertia& a, const RigidBodyInertia& b) {
  RigidBodyInertia out;
  out.mass_kg = a.mass_kg + b.mass_kg;
  out.com_m = (a.mass_kg * a.com_m + b.mass_kg * b.com_m) / out.mass_kg;
  out.inertia_com_kgm2.setZero();
  for (const RigidBodyInertia* p : {&a, &b}) {
    const Eigen::Vector3d d = p->com_m - out.com_m;
    out.inertia_com_kgm2 +=
        p->inertia_com_kgm2 +
        p->mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

const urdf::Joint& FindJoint(const std::string& source, const urdf::ModelInterface& urdf,
                             const std::string& name) {
  const auto it = urdf.joints_.find(name);
  if (it == urdf.joints_.end() || !it->second) Fail(source, "joint '" + name + "'", "missing");
  return *it->second;
}

const urdf::Link& FindLink(const std::string& source, const urdf::ModelInterface& urdf,
                           const std::string& name) {
  const auto it = urdf.links_.find(name);
  if (it == urdf.links_.end() || !it->second) Fail(source, "link '" + name + "'", "missing");
  return *it->second;
}

// Reads one revolute leg joint; `expected_axis` is checked up to sign.
JointModel ReadRevolute(const std::string& source, const urdf::ModelInterface& urdf,
                        const std::string& name, const std::string& parent,
                        const std::string& child, const Eigen::Vector3d& expected_axis,
                        const char* axis_name, int parent_body, double armature) {
  const urdf::Joint& j = FindJoint(source, urdf, name);
  const std::string element = "joint '" + name + "'";
  if (j.type != urdf::Joint::REVOLUTE) Fail(source, element, "type must be revolute");
  if (j.parent_link_name != parent || j.child_link_name != child) {
    Fail(source, element,
         "must connect parent '" + parent + "' to child '" + child + "' (got '" +
             j.parent_link_name + "' -> '" + j.child_link_name + "')");
  }
  JointModel out;
  out.name = name;
  out.child_link = child;
  out.parent_body = parent_body;
  out.axis = ToEigen(j.axis);
  if (!out.axis.allFinite() || std::abs(out.axis.norm() - 1.0) > 1e-6) {
    Fail(source, element + " <axis>", "must be a unit vector");
  }
  out.axis.normalize();
  if (std::abs(std::abs(out.axis.dot(expected_axis)) - 1.0) > kAxisTolerance) {
    Fail(source, element + " <axis>",
         std::string("leg joint must rotate about ") + axis_name + " (got " + Num(out.axis.x()) +
             " " + Num(out.axis.y()) + " " + Num(out.axis.z()) + ")");
  }
  out.R_parent_joint = ToEigen(j.parent_to_joint_origin_transform.rotation);
  out.p_parent_joint = ToEigen(j.parent_to_joint_origin_transform.position);
  if (!out.p_parent_joint.allFinite()) Fail(source, element + " <origin>", "non-finite xyz");
  if (!j.limits) Fail(source, element, "missing <limit>");
  out.lower_rad = j.limits->lower;
  out.upper_rad = j.limits->upper;
  out.effort_limit_nm = j.limits->effort;
  out.velocity_limit_rad_s = j.limits->velocity;
  if (!(out.lower_rad < out.upper_rad)) {
    Fail(source, element + " <limit>",
         "lower must be < upper (got " + Num(out.lower_rad) + ", " + Num(out.upper_rad) + ")");
  }
  if (!(out.effort_limit_nm > 0.0)) {
    Fail(source, element + " <limit>", "effort must be > 0 (got " + Num(out.effort_limit_nm) + ")");
  }
  if (!(out.velocity_limit_rad_s > 0.0)) {
    Fail(source, element + " <limit>",
         "velocity must be > 0 (got " + Num(out.velocity_limit_rad_s) + ")");
  }
  if (!j.dynamics) Fail(source, element, "missing <dynamics damping friction>");
  out.damping_nms_per_rad = j.dynamics->damping;
  out.friction_nm = j.dynamics->friction;
  if (!(out.damping_nms_per_rad >= 0.0) || !(out.friction_nm >= 0.0)) {
    Fail(source, element + " <dynamics>", "damping and friction must be >= 0");
  }
  out.armature_kgm2 = armature;
  return out;
}

bool IsZero(double v) { return std::abs(v) < kExactTolerance; }

LegGeometry DeriveGeometry(const std::array<const JointModel*, 3>& j,
                           const Eigen::Vector3d& p_shank_foot) {
  LegGeometry g;
  const Eigen::Vector3d& hip = j[1]->p_parent_joint;
  const Eigen::Vector3d& knee = j[2]->p_parent_joint;
  g.side_sign = hip.y() >= 0.0 ? 1.0 : -1.0;
  g.l1_m = std::abs(hip.y());
  g.l2_m = -knee.z();
  g.l3_m = -p_shank_foot.z();
  g.l4_m = p_shank_foot.y() * g.side_sign;
  const auto identity = [](const Eigen::Matrix3d& R) {
    return (R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < kExactTolerance;
  };
  g.closed_form_exact = identity(j[0]->R_parent_joint) && identity(j[1]->R_parent_joint) &&
                        identity(j[2]->R_parent_joint) &&
                        (j[0]->axis - Eigen::Vector3d::UnitX()).norm() < 1e-12 &&
                        (j[1]->axis + Eigen::Vector3d::UnitY()).norm() < 1e-12 &&
                        (j[2]->axis + Eigen::Vector3d::UnitY()).norm() < 1e-12 && IsZero(hip.x()) &&
                        IsZero(hip.z()) && IsZero(knee.x()) && IsZero(knee.y()) &&
                        IsZero(p_shank_foot.x()) && g.l2_m > 0.0 && g.l3_m > 0.0;
  return g;
}

RobotModel Build(const urdf::ModelInterface& urdf, const std::string& source,
                 const RobotModelOptions& options) {
  RobotModel model;
  model.source = source;
  model.gravity_W = options.gravity_W;
  const urdf::LinkConstSharedPtr root = urdf.getRoot();
  if (!root || root->name != model.trunk_link) {
    Fail(source, "robot", "root link must be 'trunk' (got '" + (root ? root->name : "") + "')");
  }
  std::set<std::string> expected_links = {model.trunk_link};
  std::set<std::string> expected_joints;
  model.bodies[0] = ReadInertia(source, *root);

  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string L = kLegNames[leg];
    const std::string abad = L + "_abad", thigh = L + "_thigh", shank = L + "_shank",
                      foot = L + "_foot";
    const std::array<std::string, 3> links = {abad, thigh, shank};
    const std::array<std::string, 3> parents = {model.trunk_link, abad, thigh};
    const std::array<std::string, 3> joint_names = {L + "_abad_joint", L + "_hip_joint",
                                                    L + "_knee_joint"};
    const std::array<Eigen::Vector3d, 3> axes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                                 Eigen::Vector3d::UnitY()};
    const std::array<const char*, 3> axis_names = {"x (ab/ad)", "y (hip)", "y (knee)"};
    LegModel& lm = model.legs[leg];
    for (int k = 0; k < kJointsPerLeg; ++k) {
      const int body = BodyIndex(leg, k);
      const int parent_body = k == 0 ? 0 : body - 1;
      model.joints[body - 1] =
          ReadRevolute(source, urdf, joint_names[k], parents[k], links[k], axes[k], axis_names[k],
                       parent_body, options.joint_armature_kgm2[k]);
      model.bodies[body] = ReadInertia(source, FindLink(source, urdf, links[k]));
      lm.bodies[k] = body;
      expected_links.insert(links[k]);
      expected_joints.insert(joint_names[k]);
    }
    lm.R_trunk_hip = model.joints[lm.bodies[0] - 1].R_parent_joint;
    lm.p_trunk_hip = model.joints[lm.bodies[0] - 1].p_parent_joint;

    // Foot: a fixed joint from the shank to a link carrying a sphere collision.
    const std::string foot_joint = L + "_foot_joint";
    const urdf::Link& foot_link = FindLink(source, urdf, foot);
    if (!foot_link.parent_joint || foot_link.parent_joint->type != urdf::Joint::FIXED ||
        foot_link.parent_joint->parent_link_name != shank) {
      Fail(source, "link '" + foot + "'", "must hang from '" + shank + "' by a fixed joint");
    }
    const urdf::Joint& fj = *foot_link.parent_joint;
    const urdf::Pose& fp = fj.parent_to_joint_origin_transform;
    lm.foot_link = foot;
    lm.p_shank_foot = ToEigen(fp.position);
    if (!lm.p_shank_foot.allFinite())
      Fail(source, "joint '" + fj.name + "' <origin>", "non-finite");
    const Eigen::Matrix3d R_shank_foot = ToEigen(fp.rotation);
    if (!foot_link.collision || !foot_link.collision->geometry ||
        foot_link.collision->geometry->type != urdf::Geometry::SPHERE) {
      Fail(source, "link '" + foot + "' <collision>", "must be a <sphere> (the contact sphere)");
    }
    const auto& sphere = static_cast<const urdf::Sphere&>(*foot_link.collision->geometry);
    const Eigen::Vector3d sphere_offset = ToEigen(foot_link.collision->origin.position);
    if (sphere_offset.norm() > kExactTolerance) {
      Fail(source, "link '" + foot + "' <collision> <origin>",
           "the sphere must be centred on the foot frame origin (xyz 0 0 0)");
    }
    if (!(sphere.radius > 0.0)) {
      Fail(source, "link '" + foot + "' <sphere>",
           "radius must be > 0 (got " + Num(sphere.radius) + ")");
    }
    if (leg == 0) {
      model.foot_radius_m = sphere.radius;
    } else if (std::abs(sphere.radius - model.foot_radius_m) > 1e-12) {
      Fail(source, "link '" + foot + "' <sphere>", "radius must equal that of FR_foot");
    }
    if (foot_link.inertial) {  // optional: merged rigidly into the shank
      RigidBodyInertia fi = ReadInertia(source, foot_link);
      fi.com_m = lm.p_shank_foot + R_shank_foot * fi.com_m;
      fi.inertia_com_kgm2 = R_shank_foot * fi.inertia_com_kgm2 * R_shank_foot.transpose();
      model.bodies[lm.bodies[2]] = Merge(model.bodies[lm.bodies[2]], fi);
    }
    expected_links.insert(foot);
    expected_joints.insert(fj.name);
    lm.geometry = DeriveGeometry({&model.joints[lm.bodies[0] - 1], &model.joints[lm.bodies[1] - 1],
                                  &model.joints[lm.bodies[2] - 1]},
                                 lm.p_shank_foot);
  }
  for (const auto& [name, link] : urdf.links_) {
    if (!expected_links.count(name)) {
      Fail(source, "link '" + name + "'", "unexpected link (the model is trunk + 4 legs)");
    }
  }
  for (const auto& [name, joint] : urdf.joints_) {
    if (!expected_joints.count(name)) {
      Fail(source, "joint '" + name + "'", "unexpected joint (the model is trunk + 4 legs)");
    }
  }
  model.total_mass_kg = 0.0;
  for (const RigidBodyInertia& b : model.bodies) model.total_mass_kg += b.mass_kg;
  return model;
}

}  // namespace

RobotModel LoadRobotModelFromString(const std::string& urdf_xml, const std::string& source_name,
                                    const RobotModelOptions& options) {
  UrdfdomLogCapture log;
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  if (!urdf) Fail(source_name, "robot", "urdfdom rejected the URDF: " + log.messages());
  return Build(*urdf, source_name, options);
}

RobotModel LoadRobotModel(const std::string& urdf_path, const RobotModelOptions& options) {
  if (!std::ifstream(urdf_path)) throw ModelError(urdf_path + ": cannot open URDF file");
  UrdfdomLogCapture log;
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
  if (!urdf) Fail(urdf_path, "robot", "urdfdom rejected the URDF: " + log.messages());
  return Build(*urdf, urdf_path, options);
}

}  // namespace tvmpc::model
