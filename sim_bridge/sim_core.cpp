#include "sim_bridge/sim_core.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim_bridge/contact_model.hpp"
#include "sim_bridge/integrator_factory.hpp"
#include "sim_bridge/simbody_robot.hpp"

namespace tvmpc::sim {
namespace {

namespace st = SimTK;

Eigen::Vector3d ToEigen(const st::Vec3& v) { return {v[0], v[1], v[2]}; }
st::Vec3 ToVec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Matrix3d ToEigen(const st::Rotation& R) {
  const st::Mat33& mat = R.asMat33();
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = mat(r, c);  // element (row, col); SimTK R(j) is column j
  return m;
}
st::Rotation ToRotation(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.normalized();
  return st::Rotation(st::Quaternion(n.w(), n.x(), n.y(), n.z()));
}

// Anchor of one (sphere, surface) pair: the bristle model's attachment (see contact_model.hpp).
struct ContactPair {
  int sphere = 0;
  int surface = 0;
  bool anchored = false;
  st::Vec3 material_B{0.0};  // material point of the sphere (body frame) the bristle is attached to
  st::Vec3 anchor_W{0.0};    // where the bristle is attached on the surface
  double inverse_normal_mass = 0.0;  // n^T J M^-1 J^T n at the tick's start [1/kg]; 0 = not computed (far away)
};

// Inputs the force elements read while the integrator runs; changed only between ticks.
struct ForceInputs {
  std::array<JointCommand, kNumJoints> command{};   // active since blend_start_s
  std::array<JointCommand, kNumJoints> previous{};  // active before blend_start_s
  bool damping = true;
  bool previous_damping = true;
  double blend_start_s = -1.0;  // the drivers move from `previous` to `command` over blend_s
  double blend_s = 0.0;
  MotorParams motor;
  ContactParams contact;
  st::Vec3 push_force_W{0.0};
  double push_end_s = -1.0;
  double implicit_damping_step_s = 0.0;  // > 0: the contact damping is integrated implicitly at this step
};

// Spheres closer to the terrain than this at the start of a tick get their contact mobility computed for the
// implicit damping (a foot descends < 1 cm per tick even at a leap's landing).
constexpr double kMobilityMarginM = 0.03;

// Geometry and kinematics of one pair at a realized state (Velocity stage or later).
struct PairEval {
  bool touching = false;
  ContactKinematics kin;
  st::Vec3 station_B{0.0};  // body point at the deepest sphere point
  ContactForceResult force;
};

// Pose and velocity of one contact-carrying body, read from the State once per force evaluation (each
// MobilizedBody query is a cache lookup through Simbody's type-erased State; the station formulas below are
// the ones of MobilizedBody::findStation*, so results are bit-identical to querying per station).
struct BodyKinematics {
  const st::Transform* X_GB = nullptr;
  const st::SpatialVec* V_GB = nullptr;  // (angular, origin linear) velocity in G
};

struct Model {
  const SimbodyRobot* robot;
  const Terrain* terrain;
  const ForceInputs* inputs;
  const std::vector<ContactPair>* pairs;
  std::vector<st::MobilizedBodyIndex> contact_bodies;  // distinct bodies carrying contact spheres
  std::vector<int> sphere_body_slot;                    // sphere -> index into contact_bodies

  // Fills out[0 .. contact_bodies.size()) from a state realized to Velocity stage or later.
  void ReadBodies(const st::State& s, BodyKinematics* out) const {
    for (size_t b = 0; b < contact_bodies.size(); ++b) {
      const st::MobilizedBody& body = robot->matter.getMobilizedBody(contact_bodies[b]);
      out[b].X_GB = &body.getBodyTransform(s);
      out[b].V_GB = &body.getBodyVelocity(s);
    }
  }

  void Evaluate(const BodyKinematics& bk, const ContactPair& pair, PairEval* e) const {
    const ContactSphere& sp = robot->spheres[pair.sphere];
    const TerrainSurface& surface = terrain->surfaces[pair.surface];
    const st::Transform& X_GB = *bk.X_GB;
    const st::Vec3 c_W = X_GB * sp.center_B;
    SurfaceContact g;
    e->touching = SphereSurfaceContact(surface, ToEigen(c_W), sp.radius_m, &g);
    e->force = ContactForceResult();
    if (!e->touching) return;
    const st::Vec3 n = ToVec3(g.normal_W);
    e->station_B = ~X_GB * ToVec3(g.point_W);
    const st::Vec3& w = (*bk.V_GB)[0];
    const st::Vec3& v_o = (*bk.V_GB)[1];
    const st::Vec3 v = v_o + w % (X_GB.R() * e->station_B);
    const double vn = st::dot(v, n);
    e->kin.depth_m = g.depth_m;
    e->kin.depth_rate_m_s = -vn;
    e->kin.normal_W = g.normal_W;
    e->kin.v_t_W = ToEigen(v - vn * n);
    e->kin.anchored = pair.anchored;
    if (pair.anchored) {
      st::Vec3 stretch = X_GB * pair.material_B - pair.anchor_W;
      stretch -= st::dot(stretch, n) * n;
      e->kin.stretch_W = ToEigen(stretch);
    } else {
      e->kin.stretch_W.setZero();
    }
    e->kin.damping_scale = ImplicitDampingScale(g.depth_m, pair.inverse_normal_mass,
                                                inputs->implicit_damping_step_s, inputs->contact);
    e->force = EvaluateContactForce(e->kin, surface.friction, inputs->contact);
  }
};

// Body kinematics of every contact body at most; the robot has a handful (trunk + shanks).
constexpr int kMaxContactBodies = 16;

// q and u slots of the 12 joints in the matter subsystem's q/u vectors (fixed once the model is built).
struct JointSlots {
  std::array<int, kNumJoints> q{};
  std::array<int, kNumJoints> u{};
};

class ActuatorForce : public st::Force::Custom::Implementation {
 public:
  ActuatorForce(Model m, const JointSlots* slots) : m_(std::move(m)), slots_(slots) {}
  void calcForce(const st::State& s, st::Vector_<st::SpatialVec>&, st::Vector_<st::Vec3>&,
                 st::Vector& mobility) const override {
    const ForceInputs& in = *m_.inputs;
    const double since = s.getTime() - in.blend_start_s;
    const double alpha = in.blend_s > 0.0 && since < in.blend_s ? std::max(0.0, since / in.blend_s) : 1.0;
    const st::Vector& q_all = m_.robot->matter.getQ(s);
    const st::Vector& u_all = m_.robot->matter.getU(s);
    for (int j = 0; j < kNumJoints; ++j) {
      const double q = q_all[slots_->q[j]];
      const double qd = u_all[slots_->u[j]];
      double motor = MotorTorque(in.command[j], in.damping, q, qd, j, in.motor);
      if (alpha < 1.0) {
        motor = alpha * motor + (1.0 - alpha) * MotorTorque(in.previous[j], in.previous_damping, q, qd, j, in.motor);
      }
      mobility[slots_->u[j]] += motor + JointFrictionTorque(qd, j, in.motor);
    }
  }
  st::Real calcPotentialEnergy(const st::State&) const override { return 0.0; }

 private:
  Model m_;
  const JointSlots* slots_;
};

class ContactForce : public st::Force::Custom::Implementation {
 public:
  explicit ContactForce(Model m) : m_(std::move(m)) {}
  void calcForce(const st::State& s, st::Vector_<st::SpatialVec>& body_forces, st::Vector_<st::Vec3>&,
                 st::Vector&) const override {
    std::array<BodyKinematics, kMaxContactBodies> bodies;
    m_.ReadBodies(s, bodies.data());
    PairEval e;
    for (const ContactPair& pair : *m_.pairs) {
      const int slot = m_.sphere_body_slot[pair.sphere];
      m_.Evaluate(bodies[slot], pair, &e);
      if (e.force.normal_force_n <= 0.0) continue;
      // MobilizedBody::applyForceToBodyPoint, with the rotation already at hand.
      const st::Vec3 f = ToVec3(e.force.f_W);
      body_forces[m_.contact_bodies[slot]] += st::SpatialVec((bodies[slot].X_GB->R() * e.station_B) % f, f);
    }
    const ForceInputs& in = *m_.inputs;
    if (s.getTime() < in.push_end_s) {
      m_.robot->trunk.applyForceToBodyPoint(s, st::Vec3(0.0), in.push_force_W, body_forces);
    }
  }
  st::Real calcPotentialEnergy(const st::State& s) const override {
    std::array<BodyKinematics, kMaxContactBodies> bodies;
    m_.ReadBodies(s, bodies.data());
    double energy = 0.0;
    PairEval e;
    for (const ContactPair& pair : *m_.pairs) {
      m_.Evaluate(bodies[m_.sphere_body_slot[pair.sphere]], pair, &e);
      if (e.touching) energy += ContactElasticEnergy(e.kin, m_.inputs->contact);
    }
    return energy;
  }

 private:
  Model m_;
};

}  // namespace

struct SimCore::Impl {
  std::unique_ptr<SimbodyRobot> robot;
  ForceInputs inputs;
  std::vector<ContactPair> pairs;
  Model model{};
  JointSlots slots;
  std::unique_ptr<st::Integrator> integrator;
  std::array<JointCommand, kNumJoints> pending{};  // latest accepted command, applied at the next Step
  bool inputs_changed = true;
  bool have_command = false;
  double last_command_time_s = 0.0;
  std::mt19937_64 rng;
  std::normal_distribution<double> normal{0.0, 1.0};
  int64_t failures = 0;
  st::Vector mobility_force, mobility_accel;  // work vectors of UpdateMobility (length nu)

  st::State& State() { return integrator->updAdvancedState(); }
  const st::State& State() const { return integrator->getState(); }

  double Gaussian(double stddev) { return stddev > 0.0 ? stddev * normal(rng) : 0.0; }

  // Moves anchors once per tick: touchdown anchors at the contact point, slipping bristles are shortened
  // to the friction cap, lift-off releases. The spring force is unchanged by the re-basing, so the
  // integrator sees a continuous force.
  void UpdateAnchors(const st::State& s, const Terrain& terrain) {
    std::array<BodyKinematics, kMaxContactBodies> bodies;
    model.ReadBodies(s, bodies.data());
    PairEval e;
    for (ContactPair& pair : pairs) {
      const BodyKinematics& bk = bodies[model.sphere_body_slot[pair.sphere]];
      model.Evaluate(bk, pair, &e);
      if (!e.touching || e.force.normal_force_n <= 0.0) {
        pair.anchored = false;
        continue;
      }
      const st::Vec3 p_c = *bk.X_GB * e.station_B;
      Eigen::Vector3d stretch = Eigen::Vector3d::Zero();
      if (pair.anchored) {
        stretch = UpdateAnchorStretch(e.kin.stretch_W, e.force.normal_force_n,
                                      terrain.surfaces[pair.surface].friction, inputs.contact);
      }
      pair.anchored = true;
      pair.material_B = e.station_B;
      pair.anchor_W = p_c - ToVec3(stretch);
    }
  }

  // Inverse effective mass along the surface normal (n^T J M^-1 J^T n at the sphere's lowest point) of every pair
  // within kMobilityMarginM of touching, once per tick: one O(n) M^-1 product per such pair (the mass matrix and
  // the normal change little within a tick). Only used by the implicit damping.
  void UpdateMobility(const st::State& s, const Terrain& terrain) {
    if (!(inputs.implicit_damping_step_s > 0.0)) return;  // every inverse_normal_mass stays 0: the plain law
    const SimbodyRobot& r = *robot;
    std::array<BodyKinematics, kMaxContactBodies> bodies;
    model.ReadBodies(s, bodies.data());
    for (ContactPair& pair : pairs) {
      pair.inverse_normal_mass = 0.0;
      const ContactSphere& sp = r.spheres[pair.sphere];
      const st::Transform& X_GB = *bodies[model.sphere_body_slot[pair.sphere]].X_GB;
      SurfaceContact g;
      SphereSurfaceContact(terrain.surfaces[pair.surface], ToEigen(X_GB * sp.center_B), sp.radius_m, &g);
      if (g.depth_m < -kMobilityMarginM) continue;
      const st::Vec3 n = ToVec3(g.normal_W);
      const st::Vec3 station_B = ~X_GB * ToVec3(g.point_W);
      r.matter.multiplyByStationJacobianTranspose(s, sp.body, station_B, n, mobility_force);
      r.matter.multiplyByMInv(s, mobility_force, mobility_accel);
      pair.inverse_normal_mass = st::dot(n, r.matter.multiplyByStationJacobian(s, sp.body, station_B, mobility_accel));
    }
  }

  void StartTick(const Terrain& terrain) {
    UpdateAnchors(integrator->getState(), terrain);
    UpdateMobility(integrator->getState(), terrain);
  }
};

SimCore::SimCore(const SimConfig& config, const Terrain& terrain)
    : config_(config), terrain_(terrain), impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.robot = BuildSimbodyRobot(config.urdf_file, config.geometry.knee_radius_m,
                               config.geometry.box_corner_radius_m);
  SimbodyRobot& r = *im.robot;
  im.inputs.motor = config.motor;
  im.inputs.blend_s = config.command_blend_s;
  im.inputs.motor.viscous_nm_s_rad = r.joint_damping_nm_s_rad;
  im.inputs.motor.coulomb_nm = r.joint_friction_nm;
  im.inputs.contact = config.contact;
  im.inputs.implicit_damping_step_s =
      config.integrator.implicit_contact_damping ? config.integrator.fixed_step_s : 0.0;
  for (int s = 0; s < static_cast<int>(r.spheres.size()); ++s)
    for (int f = 0; f < static_cast<int>(terrain_.surfaces.size()); ++f) im.pairs.push_back({s, f});
  if (config.rotors.enabled) {
    AddRotors(config.rotors.gear_ratio, config.rotors.spin_inertia_kg_m2, config.rotors.transverse_inertia_kg_m2, &r);
  }
  im.model = Model{im.robot.get(), &terrain_, &im.inputs, &im.pairs, {}, {}};
  for (const ContactSphere& sp : r.spheres) {
    int slot = 0;
    while (slot < static_cast<int>(im.model.contact_bodies.size()) && im.model.contact_bodies[slot] != sp.body) ++slot;
    if (slot == static_cast<int>(im.model.contact_bodies.size())) im.model.contact_bodies.push_back(sp.body);
    im.model.sphere_body_slot.push_back(slot);
  }
  if (im.model.contact_bodies.size() > static_cast<size_t>(kMaxContactBodies)) {
    throw std::runtime_error(config.urdf_file + ": more than 16 bodies carry contact spheres");
  }
  st::Force::Gravity(r.forces, r.matter, -st::ZAxis, config.gravity_m_s2);
  st::Force::Custom(r.forces, new ActuatorForce(im.model, &im.slots));
  st::Force::Custom(r.forces, new ContactForce(im.model));
  r.system.realizeTopology();
  {
    const st::State& s = r.system.getDefaultState();  // Model stage: q/u slots are final
    for (int j = 0; j < kNumJoints; ++j) {
      im.slots.q[j] = r.joints[j].getFirstQIndex(s);
      im.slots.u[j] = r.joints[j].getFirstUIndex(s);
    }
  }
  im.integrator = MakeIntegrator(r.system, config.integrator);
  Reset(config.initial.pose);
}

SimCore::~SimCore() = default;

double SimCore::time_s() const { return static_cast<double>(tick_) * config_.time.tick_s; }

double SimCore::total_mass_kg() const { return impl_->robot->total_mass_kg; }

bool SimCore::damping_mode() const {
  return !impl_->have_command || time_s() - impl_->last_command_time_s > config_.command_timeout_s + 1e-12;
}

void SimCore::Reset(InitialPose pose) {
  const Eigen::Vector3d leg_q =
      pose == InitialPose::kFolded ? config_.initial.folded_q_rad : config_.initial.standing_q_rad;
  Eigen::Matrix<double, kNumJoints, 1> q;
  for (int leg = 0; leg < 4; ++leg) q.segment<3>(3 * leg) = leg_q;
  const double x = config_.initial.position_xy_m.x(), y = config_.initial.position_xy_m.y();
  Eigen::Quaterniond q_WB(Eigen::AngleAxisd(config_.initial.yaw_rad, Eigen::Vector3d::UnitZ()));
  double ground_z = 0.0;
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();
  const bool has_ground = TerrainHeightAndNormal(terrain_, x, y, &ground_z, &n_W);
  if (has_ground && config_.initial.align_to_terrain) {
    q_WB = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n_W) * q_WB;
  }
  // Sphere centres with the trunk at height 0, then the height giving the requested clearance.
  SimbodyRobot& r = *impl_->robot;
  st::State s = r.system.getDefaultState();
  r.trunk.setQToFitTransform(s, st::Transform(ToRotation(q_WB), st::Vec3(x, y, 0.0)));
  for (int j = 0; j < kNumJoints; ++j) r.joints[j].setOneQ(s, 0, q[j]);
  r.system.realize(s, st::Stage::Position);
  double z = 1.0;  // empty terrain: hold the trunk 1 m up
  if (!terrain_.surfaces.empty()) {
    auto clearance = [&](double dz) {
      double c = std::numeric_limits<double>::infinity();
      for (const ContactSphere& sp : r.spheres) {
        const st::Vec3 p = r.matter.getMobilizedBody(sp.body).findStationLocationInGround(s, sp.center_B);
        c = std::min(c, SphereClearance(terrain_, ToEigen(p) + Eigen::Vector3d(0, 0, dz), sp.radius_m));
      }
      return c - config_.initial.clearance_m;
    };
    double lo = ground_z - 5.0, hi = ground_z + 5.0;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      (clearance(mid) > 0.0 ? hi : lo) = mid;
    }
    z = hi;
  }
  ResetToPose(Eigen::Vector3d(x, y, z), q_WB, q);
}

bool SimCore::ResetToPose(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB,
                          const Eigen::Matrix<double, kNumJoints, 1>& q) {
  if (!p_W.allFinite() || !q_WB.coeffs().allFinite() || q_WB.norm() < 1e-6 || !q.allFinite()) return false;
  Impl& im = *impl_;
  SimbodyRobot& r = *im.robot;
  st::State s = r.system.getDefaultState();
  r.trunk.setQToFitTransform(s, st::Transform(ToRotation(q_WB), ToVec3(p_W)));
  for (int j = 0; j < kNumJoints; ++j) {
    r.joints[j].setOneQ(s, 0, q[j]);
    if (!r.rotors[j].isEmptyHandle()) r.rotors[j].setOneQ(s, 0, r.gear_ratio[j] * q[j]);
  }
  s.updU() = 0.0;
  s.setTime(0.0);
  for (ContactPair& pair : im.pairs) pair.anchored = false;
  im.inputs.command = {};
  im.inputs.previous = {};
  im.pending = {};
  im.inputs.damping = true;
  im.inputs.previous_damping = true;
  im.inputs.blend_start_s = -1.0;
  im.inputs.push_end_s = -1.0;
  im.have_command = false;
  im.last_command_time_s = 0.0;
  im.rng.seed(config_.noise_seed);
  im.normal.reset();
  tick_ = 0;
  im.integrator->initialize(s);
  im.StartTick(terrain_);
  im.inputs_changed = false;
  return true;
}

CommandCheck SimCore::SubmitCommand(const LowCmdInput& cmd) {
  for (const JointCommand& jc : cmd.joints) {
    const CommandCheck check = ValidateJointCommand(jc, config_.motor);
    switch (check) {
      case CommandCheck::kOk: continue;
      case CommandCheck::kNonFinite: ++counters_.rejected_non_finite; return check;
      case CommandCheck::kBadGain: ++counters_.rejected_gain; return check;
      case CommandCheck::kBadMode: ++counters_.rejected_mode; return check;
      case CommandCheck::kBadFeedForward: ++counters_.rejected_feed_forward; return check;
    }
  }
  ++counters_.accepted;
  Impl& im = *impl_;
  im.pending = cmd.joints;
  im.have_command = true;
  im.last_command_time_s = time_s();
  return CommandCheck::kOk;
}

StepStatus SimCore::Step() {
  Impl& im = *impl_;
  const bool damping = damping_mode();
  bool same = damping == im.inputs.damping;
  for (int j = 0; j < kNumJoints && same; ++j) {
    const JointCommand& a = im.inputs.command[j];
    const JointCommand& b = im.pending[j];
    same = a.mode == b.mode && a.q == b.q && a.dq == b.dq && a.kp == b.kp && a.kd == b.kd && a.tau == b.tau;
  }
  if (!same) {
    im.inputs.previous = im.inputs.command;
    im.inputs.previous_damping = im.inputs.damping;
    im.inputs.blend_start_s = im.integrator->getTime();
    if (config_.integrator.restart_on_command || damping != im.inputs.damping) im.inputs_changed = true;
  }
  im.inputs.command = im.pending;
  im.inputs.damping = damping;
  if (im.inputs_changed) {
    // A new command is a step change of the joint torques: restart the multistep history there.
    im.State().invalidateAllCacheAtOrAbove(st::Stage::Dynamics);
    im.integrator->reinitialize(st::Stage::Dynamics, false);
    im.inputs_changed = false;
  }
  const double t_target = static_cast<double>(tick_ + 1) * config_.time.tick_s;
  try {
    for (int guard = 0; im.integrator->getTime() < t_target - 1e-12; ++guard) {
      if (guard > 100000) {
        ++im.failures;
        return StepStatus::kIntegratorFailed;
      }
      im.integrator->stepTo(t_target);
    }
  } catch (const std::exception&) {
    ++im.failures;
    return StepStatus::kIntegratorFailed;
  }
  ++tick_;
  im.StartTick(terrain_);
  im.State().invalidateAllCacheAtOrAbove(st::Stage::Dynamics);
  return StepStatus::kOk;
}

void SimCore::Push(const Eigen::Vector3d& force_W, double duration_s) {
  if (!force_W.allFinite() || !std::isfinite(duration_s) || duration_s < 0.0) return;
  impl_->inputs.push_force_W = ToVec3(force_W);
  impl_->inputs.push_end_s = time_s() + duration_s;
  impl_->inputs_changed = true;
}

void SimCore::Sense(LowStateOutput* out) {
  Impl& im = *impl_;
  const SimbodyRobot& r = *im.robot;
  const st::State& s = im.State();
  r.system.realize(s, st::Stage::Acceleration);
  out->tick = tick_;
  out->sim_time_s = time_s();
  out->damping_mode = damping_mode();
  for (int j = 0; j < kNumJoints; ++j) {
    const double q = r.joints[j].getOneQ(s, 0);
    const double qd = r.joints[j].getOneU(s, 0);
    out->tau_est[j] = MotorTorque(im.inputs.command[j], out->damping_mode, q, qd, j, im.inputs.motor);
    out->q[j] = q + im.Gaussian(config_.encoders.q_noise_std_rad);
    out->dq[j] = qd + im.Gaussian(config_.encoders.dq_noise_std_rad_s);
  }
  const Eigen::Matrix3d R_WB = ToEigen(r.trunk.getBodyRotation(s));
  const Eigen::Matrix3d R_BI = RotationFromRpy(config_.imu.rpy_in_trunk_rad);
  Eigen::Matrix3d R_WI = R_WB * R_BI;
  const Eigen::Vector3d omega_W = ToEigen(r.trunk.getBodyAngularVelocity(s));
  const Eigen::Vector3d a_W =
      ToEigen(r.trunk.findStationAccelerationInGround(s, ToVec3(config_.imu.position_in_trunk_m)));
  const Eigen::Vector3d g_W(0.0, 0.0, -config_.gravity_m_s2);
  Eigen::Vector3d gyro = R_WI.transpose() * omega_W + config_.imu.gyro_bias_rad_s;
  Eigen::Vector3d accel = R_WI.transpose() * (a_W - g_W) + config_.imu.accel_bias_m_s2;
  for (int i = 0; i < 3; ++i) {
    gyro[i] += im.Gaussian(config_.imu.gyro_noise_std_rad_s);
    accel[i] += im.Gaussian(config_.imu.accel_noise_std_m_s2);
  }
  if (config_.imu.orientation_noise_std_rad > 0.0) {
    Eigen::Vector3d rot;
    for (int i = 0; i < 3; ++i) rot[i] = im.Gaussian(config_.imu.orientation_noise_std_rad);
    const double angle = rot.norm();
    if (angle > 0.0) R_WI = R_WI * Eigen::AngleAxisd(angle, rot / angle).toRotationMatrix();
  }
  const Eigen::Quaterniond q_WI(R_WI);
  out->imu_quaternion_wxyz = {q_WI.w(), q_WI.x(), q_WI.y(), q_WI.z()};
  for (int i = 0; i < 3; ++i) {
    out->gyro_rad_s[i] = gyro[i];
    out->accel_m_s2[i] = accel[i];
  }
}

void SimCore::GetGroundTruth(GroundTruthOutput* out) const {
  const Impl& im = *impl_;
  const SimbodyRobot& r = *im.robot;
  const st::State& s = im.State();
  r.system.realize(s, st::Stage::Dynamics);
  out->tick = tick_;
  out->sim_time_s = time_s();
  const st::Transform& X_WB = r.trunk.getBodyTransform(s);
  out->position_W = ToEigen(X_WB.p());
  const st::Quaternion qb = X_WB.R().convertRotationToQuaternion();
  out->quaternion_WB = Eigen::Quaterniond(qb[0], qb[1], qb[2], qb[3]);
  out->velocity_W = ToEigen(r.trunk.getBodyOriginVelocity(s));
  out->omega_W = ToEigen(r.trunk.getBodyAngularVelocity(s));
  for (int leg = 0; leg < 4; ++leg) {
    const ContactSphere& sp = r.spheres[r.foot_sphere[leg]];
    out->foot_position_W[leg] = ToEigen(r.matter.getMobilizedBody(sp.body).findStationLocationInGround(s, sp.center_B));
    out->foot_force_W[leg].setZero();
    out->foot_contact[leg] = false;
  }
  out->other_contact_force_W.setZero();
  out->other_contacts = 0;
  std::array<BodyKinematics, kMaxContactBodies> bodies;
  im.model.ReadBodies(s, bodies.data());
  PairEval e;
  for (const ContactPair& pair : im.pairs) {
    im.model.Evaluate(bodies[im.model.sphere_body_slot[pair.sphere]], pair, &e);
    if (e.force.normal_force_n <= 0.0) continue;
    const int foot = r.spheres[pair.sphere].foot;
    if (foot >= 0) {
      out->foot_force_W[foot] += e.force.f_W;
      out->foot_contact[foot] = true;
    } else {
      out->other_contact_force_W += e.force.f_W;
      ++out->other_contacts;
    }
  }
  out->kinetic_energy_j = r.system.calcKineticEnergy(s);
  out->potential_energy_j = r.system.calcPotentialEnergy(s);
  for (int j = 0; j < kNumJoints; ++j) {
    out->q[j] = r.joints[j].getOneQ(s, 0);
    out->dq[j] = r.joints[j].getOneU(s, 0);
  }
}

IntegratorStats SimCore::integrator_stats() const {
  const st::Integrator& integ = *impl_->integrator;
  IntegratorStats stats;
  stats.steps_taken = integ.getNumStepsTaken();
  stats.realizations = integ.getNumRealizations();
  stats.error_test_failures = integ.getNumErrorTestFailures();
  stats.convergence_failures = integ.getNumConvergenceTestFailures();
  stats.iterations = integ.getNumIterations();
  stats.failures = impl_->failures;
  return stats;
}

}  // namespace tvmpc::sim
