// Loader: the project URDF's facts, and a ModelError naming file + element for every kind of
// malformed input urdfdom lets through (or rejects).

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/model/dynamics.hpp"
#include "common/model/leg_kinematics.hpp"
#include "common/model/robot_model.hpp"
#include "common/model/tests/model_test_support.hpp"

namespace tvmpc::model::test {
namespace {

std::string ReadUrdf() {
  std::ifstream in(UrdfPath());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces the first `from` after `anchor` by `to`; fails the test if either is missing.
std::string Edit(std::string text, const std::string& anchor, const std::string& from,
                 const std::string& to) {
  const size_t a = text.find(anchor);
  EXPECT_NE(a, std::string::npos) << anchor;
  const size_t f = text.find(from, a);
  EXPECT_NE(f, std::string::npos) << from;
  if (a == std::string::npos || f == std::string::npos) return text;
  return text.replace(f, from.size(), to);
}

// Expects LoadRobotModelFromString to throw a ModelError mentioning every given fragment.
void ExpectModelError(const std::string& xml, const std::vector<std::string>& fragments) {
  try {
    LoadRobotModelFromString(xml, "test.urdf");
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("test.urdf"), std::string::npos) << msg;
    for (const auto& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

const char kThigh[] = "<link name=\"FL_thigh\">";
const char kHip[] = "<joint name=\"FL_hip_joint\"";

TEST(RobotModelTest, LoadsMiniCheetahFacts) {
  const RobotModel m = LoadRobotModel(UrdfPath());
  EXPECT_NEAR(m.total_mass_kg, 8.912, 1e-9);  // 3.3 + 4 (0.54 + 0.634 + 0.064) + 12 * 0.055
  EXPECT_NEAR(m.bodies[0].mass_kg, 3.3 + 4 * 0.055, 1e-12);
  EXPECT_DOUBLE_EQ(m.foot_radius_m, 0.02);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegGeometry& g = m.legs[leg].geometry;
    EXPECT_TRUE(g.closed_form_exact) << kLegNames[leg];
    EXPECT_DOUBLE_EQ(g.l1_m, 0.062);
    EXPECT_DOUBLE_EQ(g.l2_m, 0.209);
    EXPECT_DOUBLE_EQ(g.l3_m, 0.195);
    EXPECT_DOUBLE_EQ(g.l4_m, 0.004);
    EXPECT_EQ(g.side_sign, (leg % 2 == 1) ? 1.0 : -1.0);
    const double sx = leg < 2 ? 1.0 : -1.0;
    EXPECT_TRUE(
        m.legs[leg].p_trunk_hip.isApprox(Eigen::Vector3d(sx * 0.19, g.side_sign * 0.049, 0)));
    const JointModel& knee = m.joints[JointIndex(leg, 2)];
    EXPECT_EQ(knee.name, std::string(kLegNames[leg]) + "_knee_joint");
    EXPECT_DOUBLE_EQ(knee.effort_limit_nm, 26.0);
    EXPECT_DOUBLE_EQ(knee.velocity_limit_rad_s, 25.7);
    EXPECT_DOUBLE_EQ(m.joints[JointIndex(leg, 0)].effort_limit_nm, 17.0);
    EXPECT_DOUBLE_EQ(m.joints[JointIndex(leg, 1)].velocity_limit_rad_s, 40.0);
    EXPECT_DOUBLE_EQ(knee.damping_nms_per_rad, 0.01);
    EXPECT_DOUBLE_EQ(knee.friction_nm, 0.2);
    EXPECT_EQ(knee.armature_kgm2, 0.0);
  }
  // Right legs mirror left ones about x-z: CoM y and the xy/yz products flip.
  const Eigen::Matrix3d S = Eigen::Vector3d(1, -1, 1).asDiagonal();
  for (int k = 0; k < 3; ++k) {
    const RigidBodyInertia& right = m.bodies[BodyIndex(0, k)];
    const RigidBodyInertia& left = m.bodies[BodyIndex(1, k)];
    EXPECT_NEAR(right.mass_kg, left.mass_kg, 1e-15);
    EXPECT_LT((right.com_m - S * left.com_m).norm(), 1e-15);
    EXPECT_LT((right.inertia_com_kgm2 - S * left.inertia_com_kgm2 * S).norm(), 1e-15);
  }
  // Lumped rotors: ab/ad link = 0.54 + hip rotor, thigh = 0.634 + knee rotor.
  EXPECT_NEAR(m.bodies[BodyIndex(1, 0)].mass_kg, 0.595, 1e-12);
  EXPECT_NEAR(m.bodies[BodyIndex(1, 1)].mass_kg, 0.689, 1e-12);
}

TEST(RobotModelTest, ArmatureOptionFillsJoints) {
  RobotModelOptions options;
  options.joint_armature_kgm2 = kMiniCheetahRotorArmatureKgm2;
  const RobotModel m = LoadRobotModel(UrdfPath(), options);
  EXPECT_NEAR(m.joints[JointIndex(2, 2)].armature_kgm2, 9.33 * 9.33 * 63e-6, 1e-15);
  EXPECT_NEAR(m.joints[JointIndex(3, 0)].armature_kgm2, 36 * 63e-6, 1e-15);
}

TEST(RobotModelTest, RotatedFramesDescribeTheSameRobot) {
  // FL written MIT-style: thigh and shank frames turned by pi about z at the hip (joint origin
  // rpy), hip/knee axes +y in those frames, thigh inertial given with its own rpy. Same
  // physical robot, so kinematics and dynamics must not change; only the closed form is lost.
  std::string xml = ReadUrdf();
  xml = Edit(xml, kHip, "<origin xyz=\"0 0.062 0\" rpy=\"0 0 0\"/>",
             "<origin xyz=\"0 0.062 0\" rpy=\"0 0 3.141592653589793\"/>");
  xml = Edit(xml, kHip, "<axis xyz=\"0 -1 0\"/>", "<axis xyz=\"0 1 0\"/>");
  xml =
      Edit(xml, "<joint name=\"FL_knee_joint\"", "<axis xyz=\"0 -1 0\"/>", "<axis xyz=\"0 1 0\"/>");
  xml = Edit(xml, kThigh, "<origin xyz=\"0 -0.01472278665 -0.01840348331\" rpy=\"0 0 0\"/>",
             "<origin xyz=\"0 0.01472278665 -0.01840348331\" rpy=\"0 0 3.141592653589793\"/>");
  xml = Edit(xml, "<joint name=\"FL_foot_joint\"", "<origin xyz=\"0 0.004 -0.195\"",
             "<origin xyz=\"0 -0.004 -0.195\"");
  const RobotModel turned = LoadRobotModelFromString(xml, "turned.urdf");
  const RobotModel original = LoadRobotModel(UrdfPath());
  EXPECT_FALSE(turned.legs[1].geometry.closed_form_exact);
  EXPECT_TRUE(turned.legs[0].geometry.closed_form_exact);
  RobotData a(original), b(turned);
  RandomState rs(41);
  for (int i = 0; i < 20; ++i) {
    const ConfigVector q = rs.Config();
    const VelocityVector v = rs.Velocity();
    ASSERT_EQ(ComputeDynamics(original, a, q, v), ModelStatus::kOk);
    ASSERT_EQ(ComputeDynamics(turned, b, q, v), ModelStatus::kOk);
    EXPECT_LT(RelativeError(b.M, a.M), 1e-12);
    EXPECT_LT(RelativeError(b.h, a.h), 1e-12);
    EXPECT_LT(RelativeError(b.J_W_foot[1], a.J_W_foot[1]), 1e-12);
    EXPECT_LT(RelativeError(b.Jdot_v_W_foot[1], a.Jdot_v_W_foot[1]), 1e-12);
    EXPECT_LT((b.p_W_foot[1] - a.p_W_foot[1]).norm(), 1e-12);
    Eigen::Vector3d p_a, p_b;
    LegKinematicsBody(original, 1, q.segment<3>(kQJoints + 3), &p_a, nullptr);
    LegKinematicsBody(turned, 1, q.segment<3>(kQJoints + 3), &p_b, nullptr);
    EXPECT_LT((p_b - p_a).norm(), 1e-12);
  }
}

TEST(RobotModelTest, MissingFileNamesPath) {
  try {
    LoadRobotModel("/nonexistent/robot.urdf");
    ADD_FAILURE();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

TEST(RobotModelTest, RejectsZeroMass) {
  ExpectModelError(Edit(ReadUrdf(), kThigh, "<mass value=\"0.689\"/>", "<mass value=\"0\"/>"),
                   {"FL_thigh", "mass"});
}

TEST(RobotModelTest, RejectsNegativeMass) {
  ExpectModelError(Edit(ReadUrdf(), kThigh, "<mass value=\"0.689\"/>", "<mass value=\"-1\"/>"),
                   {"FL_thigh", "mass"});
}

TEST(RobotModelTest, RejectsMalformedMass) {
  ExpectModelError(Edit(ReadUrdf(), kThigh, "<mass value=\"0.689\"/>", "<mass value=\"0.6x9\"/>"),
                   {"FL_thigh", "mass"});
}

TEST(RobotModelTest, RejectsMissingInertial) {
  std::string xml = ReadUrdf();
  const size_t a = xml.find(kThigh);
  const size_t b = xml.find("<inertial>", a), e = xml.find("</inertial>", a);
  xml.erase(b, e + std::string("</inertial>").size() - b);
  ExpectModelError(xml, {"FL_thigh", "inertial"});
}

TEST(RobotModelTest, RejectsNonPositiveDefiniteInertia) {
  std::string xml = ReadUrdf();
  const size_t a = xml.find(kThigh);
  const size_t b = xml.find("ixx=\"", a) + 5;
  xml.replace(b, xml.find('"', b) - b, "-0.002");
  ExpectModelError(xml, {"FL_thigh", "positive definite"});
}

TEST(RobotModelTest, RejectsTriangleInequalityViolation) {
  std::string xml = ReadUrdf();
  const size_t a = xml.find("<link name=\"HL_shank\">");
  const size_t b = xml.find("izz=\"", a) + 5;
  xml.replace(b, xml.find('"', b) - b, "0.01");  // 0.000245 + 0.000248 < 0.01
  ExpectModelError(xml, {"HL_shank", "triangle"});
}

TEST(RobotModelTest, RejectsMissingLimit) {
  std::string xml = ReadUrdf();
  const size_t a = xml.find(kHip);
  const size_t b = xml.find("<limit", a), e = xml.find("/>", b);
  xml.erase(b, e + 2 - b);
  ExpectModelError(xml, {"FL_hip_joint", "limit"});
}

TEST(RobotModelTest, RejectsZeroEffortLimit) {
  ExpectModelError(Edit(ReadUrdf(), kHip, "effort=\"17.0\"", "effort=\"0\""),
                   {"FL_hip_joint", "effort"});
}

TEST(RobotModelTest, RejectsInvertedPositionLimits) {
  ExpectModelError(Edit(ReadUrdf(), kHip, "lower=\"-3.0\"", "lower=\"3.5\""),
                   {"FL_hip_joint", "lower"});
}

TEST(RobotModelTest, RejectsMissingDynamics) {
  ExpectModelError(Edit(ReadUrdf(), kHip, "<dynamics damping=\"0.01\" friction=\"0.2\"/>", ""),
                   {"FL_hip_joint", "dynamics"});
}

TEST(RobotModelTest, RejectsHipAboutX) {
  ExpectModelError(Edit(ReadUrdf(), kHip, "<axis xyz=\"0 -1 0\"/>", "<axis xyz=\"1 0 0\"/>"),
                   {"FL_hip_joint", "axis", "y"});
}

TEST(RobotModelTest, RejectsAbadAboutZ) {
  ExpectModelError(Edit(ReadUrdf(), "<joint name=\"HR_abad_joint\"", "<axis xyz=\"1 0 0\"/>",
                        "<axis xyz=\"0 0 1\"/>"),
                   {"HR_abad_joint", "axis"});
}

TEST(RobotModelTest, RejectsKneeAsPrismatic) {
  ExpectModelError(
      Edit(ReadUrdf(), "<joint name=\"FR_knee_joint\"", "type=\"revolute\"", "type=\"prismatic\""),
      {"FR_knee_joint", "revolute"});
}

TEST(RobotModelTest, RejectsKneeOnWrongParent) {
  ExpectModelError(Edit(ReadUrdf(), "<joint name=\"FR_knee_joint\"", "<parent link=\"FR_thigh\"/>",
                        "<parent link=\"FR_abad\"/>"),
                   {"FR_knee_joint", "FR_thigh"});
}

TEST(RobotModelTest, RejectsMissingFoot) {
  std::string xml = ReadUrdf();
  const size_t lb = xml.find("<link name=\"HL_foot\">");
  xml.erase(lb, xml.find("</link>", lb) + 7 - lb);
  const size_t jb = xml.find("<joint name=\"HL_foot_joint\"");
  xml.erase(jb, xml.find("</joint>", jb) + 8 - jb);
  ExpectModelError(xml, {"HL_foot", "missing"});
}

TEST(RobotModelTest, RejectsFootWithoutSphere) {
  ExpectModelError(Edit(ReadUrdf(), "<link name=\"FL_foot\">", "<sphere radius=\"0.02\"/>",
                        "<box size=\"0.02 0.02 0.02\"/>"),
                   {"FL_foot", "sphere"});
}

TEST(RobotModelTest, RejectsUnexpectedLink) {
  ExpectModelError(Edit(ReadUrdf(), "</robot>", "</robot>",
                        "<link name=\"camera\"/><joint name=\"camera_joint\" type=\"fixed\">"
                        "<parent link=\"trunk\"/><child link=\"camera\"/></joint></robot>"),
                   {"camera", "unexpected"});
}

TEST(RobotModelTest, RejectsWrongRoot) {
  std::string xml = ReadUrdf();
  size_t pos;
  while ((pos = xml.find("\"trunk\"")) != std::string::npos) xml.replace(pos, 7, "\"base\"");
  ExpectModelError(xml, {"root link", "trunk"});
}

}  // namespace
}  // namespace tvmpc::model::test
