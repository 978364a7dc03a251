#include "sim_bridge/simbody_robot.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

#include <urdf_parser/urdf_parser.h>

namespace tvmpc::sim {
namespace {

namespace st = SimTK;

constexpr std::array<const char*, 4> kLegNames{"FR", "FL", "HR", "HL"};

struct BuildContext {
  std::string file;
  const urdf::ModelInterface* model = nullptr;
};

[[noreturn]] void Fail(const BuildContext& ctx, const std::string& element, const std::string& what) {
  throw std::runtime_error(ctx.file + ": " + element + ": " + what);
}

st::Transform ToTransform(const urdf::Pose& pose) {
  double qx, qy, qz, qw;
  pose.rotation.getQuaternion(qx, qy, qz, qw);
  const st::Rotation R(st::Quaternion(qw, qx, qy, qz));
  return st::Transform(R, st::Vec3(pose.position.x, pose.position.y, pose.position.z));
}

Eigen::Matrix3d ToEigen(const st::Rotation& R) {
  const st::Mat33& mat = R.asMat33();
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = mat(r, c);  // element (row, col); SimTK R(j) is column j
  return m;
}
Eigen::Vector3d ToEigen(const st::Vec3& v) { return {v[0], v[1], v[2]}; }

// Mass, first moment and inertia about the body origin, accumulated over merged links (body frame).
struct MassAccumulator {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();
  std::vector<std::string> warnings;

  void Add(double m, const Eigen::Vector3d& com_B, const Eigen::Matrix3d& inertia_com_B) {
    mass += m;
    first_moment += m * com_B;
    inertia_origin += inertia_com_B + m * (com_B.squaredNorm() * Eigen::Matrix3d::Identity() -
                                           com_B * com_B.transpose());
  }
  st::MassProperties ToMassProperties() const {
    const Eigen::Vector3d com = mass > 0.0 ? Eigen::Vector3d(first_moment / mass) : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d& I = inertia_origin;
    return st::MassProperties(mass, st::Vec3(com.x(), com.y(), com.z()),
                              st::Inertia(st::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                                          st::Vec3(I(0, 1), I(0, 2), I(1, 2))));
  }
};

void AddLinkInertia(const BuildContext& ctx, const urdf::Link& link, const st::Transform& X_BL,
                    MassAccumulator* acc) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  const std::string element = "link '" + link.name + "' <inertial>";
  if (!std::isfinite(in.mass) || in.mass <= 0.0) Fail(ctx, element, "mass must be a positive number");
  Eigen::Matrix3d I_I;
  I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!I_I.allFinite()) Fail(ctx, element, "inertia entries must be finite");
  if (in.ixx <= 0.0 || in.iyy <= 0.0 || in.izz <= 0.0 || in.ixx + in.iyy < in.izz ||
      in.iyy + in.izz < in.ixx || in.ixx + in.izz < in.iyy) {
    Fail(ctx, element, "inertia must be positive with the triangle inequality");
  }
  // A physical inertia has |2 I_xy| <= I_zz (and cyclic). Some CAD figures (MIT's thigh link) violate it;
  // Simbody refuses such bodies, so the products are scaled down to the limit and the change reported.
  double scale = 1.0;
  const double slack = 0.999;
  if (2 * std::abs(in.ixy) > in.izz) scale = std::min(scale, slack * in.izz / (2 * std::abs(in.ixy)));
  if (2 * std::abs(in.ixz) > in.iyy) scale = std::min(scale, slack * in.iyy / (2 * std::abs(in.ixz)));
  if (2 * std::abs(in.iyz) > in.ixx) scale = std::min(scale, slack * in.ixx / (2 * std::abs(in.iyz)));
  if (scale < 1.0) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (r != c) I_I(r, c) *= scale;
    acc->warnings.push_back(element + ": products of inertia violate |2 I_xy| <= I_zz; scaled by " +
                            std::to_string(scale));
  }
  const st::Transform X_BI = X_BL * ToTransform(in.origin);
  const Eigen::Matrix3d R = ToEigen(X_BI.R());
  acc->Add(in.mass, ToEigen(X_BI.p()), R * I_I * R.transpose());
}

void AddLinkCollisions(const BuildContext& ctx, const urdf::Link& link, const st::Transform& X_BL,
                       st::MobilizedBodyIndex body, double corner_radius, SimbodyRobot* robot) {
  for (const urdf::CollisionSharedPtr& col : link.collision_array) {
    if (!col || !col->geometry) continue;
    const st::Transform X_BC = X_BL * ToTransform(col->origin);
    const std::string element = "link '" + link.name + "' <collision>";
    if (col->geometry->type == urdf::Geometry::SPHERE) {
      const auto& sphere = static_cast<const urdf::Sphere&>(*col->geometry);
      if (!(sphere.radius > 0.0)) Fail(ctx, element, "sphere radius must be positive");
      robot->spheres.push_back({body, X_BC.p(), sphere.radius, -1, link.name});
    } else if (col->geometry->type == urdf::Geometry::BOX) {
      const auto& box = static_cast<const urdf::Box&>(*col->geometry);
      const st::Vec3 half(box.dim.x / 2, box.dim.y / 2, box.dim.z / 2);
      if (!(half.norm() > 0.0)) Fail(ctx, element, "box size must be positive");
      for (int corner = 0; corner < 8; ++corner) {
        st::Vec3 p_C;
        for (int i = 0; i < 3; ++i) {
          const double inset = std::max(half[i] - corner_radius, 0.0);
          p_C[i] = ((corner >> i) & 1) ? inset : -inset;
        }
        robot->spheres.push_back(
            {body, X_BC * p_C, corner_radius, -1, link.name + "_corner" + std::to_string(corner)});
      }
    }
    // Cylinders and meshes are not used for contact (documented in docs/simulator.md).
  }
}

// Adds `link` (already attached, with frame X_BL in `body`) and its fixed descendants to the body's
// mass accumulator; returns the revolute child joints found below, with their frame in the body.
struct PendingJoint {
  const urdf::Joint* joint;
  st::Transform X_BJ;  // joint frame (= child link frame at q = 0) in the parent body frame
};

void CollectRigidGroup(const BuildContext& ctx, const urdf::Link& link, const st::Transform& X_BL,
                       MassAccumulator* acc, std::vector<std::pair<const urdf::Link*, st::Transform>>* links,
                       std::vector<PendingJoint>* moving) {
  AddLinkInertia(ctx, link, X_BL, acc);
  links->push_back({&link, X_BL});
  for (const urdf::JointSharedPtr& joint : link.child_joints) {
    const st::Transform X_BJ = X_BL * ToTransform(joint->parent_to_joint_origin_transform);
    const urdf::LinkConstSharedPtr child = ctx.model->getLink(joint->child_link_name);
    if (!child) Fail(ctx, "joint '" + joint->name + "'", "child link not found");
    if (joint->type == urdf::Joint::FIXED) {
      CollectRigidGroup(ctx, *child, X_BJ, acc, links, moving);
    } else if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
      moving->push_back({joint.get(), X_BJ});
    } else {
      Fail(ctx, "joint '" + joint->name + "'", "only revolute, continuous and fixed joints are supported");
    }
  }
}

struct Builder {
  BuildContext ctx;
  SimbodyRobot* robot;
  double knee_radius;
  double corner_radius;
  std::map<std::string, int> joint_slot;  // joint name -> 0..11

  // Creates the bodies of the rigid group rooted at `link` attached through `make_body`, then recurses.
  void AddGroup(const urdf::Link& link, const std::function<st::MobilizedBody(const st::Body&)>& attach,
                int leg, int depth) {
    MassAccumulator acc;
    std::vector<std::pair<const urdf::Link*, st::Transform>> links;
    std::vector<PendingJoint> moving;
    CollectRigidGroup(ctx, link, st::Transform(), &acc, &links, &moving);
    if (acc.mass <= 0.0) Fail(ctx, "link '" + link.name + "'", "a moving body needs an <inertial> with mass");
    robot->total_mass_kg += acc.mass;
    robot->warnings.insert(robot->warnings.end(), acc.warnings.begin(), acc.warnings.end());
    st::MobilizedBody mobod = attach(st::Body::Rigid(acc.ToMassProperties()));
    const st::MobilizedBodyIndex index = mobod.getMobilizedBodyIndex();
    const size_t first_sphere = robot->spheres.size();
    for (const auto& [l, X_BL] : links) AddLinkCollisions(ctx, *l, X_BL, index, corner_radius, robot);
    if (depth == 3) {  // knee body: its spheres are the foot; add the knee sphere at the body origin
      for (size_t i = first_sphere; i < robot->spheres.size(); ++i) {
        if (robot->foot_sphere[leg] >= 0) Fail(ctx, "link '" + link.name + "'", "more than one foot sphere");
        robot->spheres[i].foot = leg;
        robot->foot_sphere[leg] = static_cast<int>(i);
      }
      if (robot->foot_sphere[leg] < 0) {
        Fail(ctx, "link '" + link.name + "'", "the knee body needs a sphere <collision> (the foot)");
      }
      if (knee_radius > 0.0) {
        robot->spheres.push_back({index, st::Vec3(0.0), knee_radius, -1, std::string(kLegNames[leg]) + "_knee"});
      }
    }
    for (const PendingJoint& pj : moving) {
      const urdf::Joint& j = *pj.joint;
      int child_leg = leg;
      if (depth == 0) {  // a joint on the trunk starts a leg: the child link is named <LEG>_...
        const std::string& child = j.child_link_name;
        child_leg = -1;
        for (int l = 0; l < 4; ++l)
          if (child.rfind(std::string(kLegNames[l]) + "_", 0) == 0) child_leg = l;
        if (child_leg < 0) Fail(ctx, "joint '" + j.name + "'", "child link must start with FR_, FL_, HR_ or HL_");
      }
      if (depth >= 3) Fail(ctx, "joint '" + j.name + "'", "a leg has more than 3 revolute joints");
      const st::Vec3 axis(j.axis.x, j.axis.y, j.axis.z);
      if (!(axis.norm() > 0.5)) Fail(ctx, "joint '" + j.name + "' <axis>", "axis must be a unit vector");
      const int slot = 3 * child_leg + depth;
      if (robot->joints[slot].isEmptyHandle() == false) {
        Fail(ctx, "joint '" + j.name + "'", "leg " + std::string(kLegNames[child_leg]) + " has two joints at level " +
                                               std::to_string(depth));
      }
      const st::Rotation R_JM(st::UnitVec3(axis), st::ZAxis);  // M's z axis = the URDF axis
      const st::Transform X_PF = pj.X_BJ * st::Transform(R_JM);
      const st::Transform X_BM(R_JM);
      robot->joint_frames[slot] = {mobod.getMobilizedBodyIndex(), X_PF};
      robot->joint_names[slot] = j.name;
      robot->joint_damping_nm_s_rad[slot] = j.dynamics ? j.dynamics->damping : 0.0;
      robot->joint_friction_nm[slot] = j.dynamics ? j.dynamics->friction : 0.0;
      const urdf::LinkConstSharedPtr child = ctx.model->getLink(j.child_link_name);
      SimbodyRobot* r = robot;
      AddGroup(*child,
               [r, &mobod, &X_PF, &X_BM, slot](const st::Body& body) -> st::MobilizedBody {
                 r->joints[slot] = st::MobilizedBody::Pin(mobod, X_PF, body, X_BM);
                 return r->joints[slot];
               },
               child_leg, depth + 1);
    }
  }
};

}  // namespace

void AddRotors(const Eigen::Vector3d& gear_ratio, double spin_inertia, double transverse_inertia,
               SimbodyRobot* robot) {
  constexpr double kRotorMassKg = 1e-3;  // Simbody bodies need mass; the real rotor mass is in the URDF links
  const st::MassProperties props(kRotorMassKg, st::Vec3(0.0),
                                 st::Inertia(transverse_inertia, transverse_inertia, spin_inertia));
  for (int j = 0; j < kNumJoints; ++j) {
    const auto& [parent, X_PF] = robot->joint_frames[j];
    robot->rotors[j] = st::MobilizedBody::Pin(robot->matter.updMobilizedBody(parent), X_PF,
                                              st::Body::Rigid(props), st::Transform());
    robot->gear_ratio[j] = gear_ratio[j % 3];
    st::Vector coefficients(3);
    coefficients[0] = -robot->gear_ratio[j];  // f(q_joint, q_rotor) = q_rotor - gr q_joint = 0
    coefficients[1] = 1.0;
    coefficients[2] = 0.0;
    std::vector<st::MobilizedBodyIndex> bodies{robot->joints[j].getMobilizedBodyIndex(),
                                               robot->rotors[j].getMobilizedBodyIndex()};
    std::vector<st::MobilizerQIndex> coords{st::MobilizerQIndex(0), st::MobilizerQIndex(0)};
    st::Constraint::CoordinateCoupler(robot->matter, new st::Function::Linear(coefficients), bodies, coords);
  }
}

std::unique_ptr<SimbodyRobot> BuildSimbodyRobot(const std::string& urdf_path, double knee_radius_m,
                                                double box_corner_radius_m) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error(urdf_path + ": cannot read or parse the URDF");
  auto robot = std::make_unique<SimbodyRobot>();
  Builder b{{urdf_path, model.get()}, robot.get(), knee_radius_m, box_corner_radius_m, {}};
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) Fail(b.ctx, "<robot>", "no root link");
  SimbodyRobot* r = robot.get();
  b.AddGroup(*root,
             [r](const st::Body& body) -> st::MobilizedBody {
               r->trunk = st::MobilizedBody::Free(r->matter.Ground(), st::Transform(), body, st::Transform());
               return r->trunk;
             },
             -1, 0);
  for (int j = 0; j < kNumJoints; ++j) {
    if (robot->joints[j].isEmptyHandle()) {
      Fail(b.ctx, std::string("leg ") + kLegNames[j / 3], "expected 3 revolute joints ab/ad, hip, knee");
    }
  }
  return robot;
}

}  // namespace tvmpc::sim
