#include "sim_bridge/sim_config.hpp"

#include <cmath>
#include <filesystem>

#include "common/config/yaml_config.hpp"
#include "sim_bridge/integrator_factory.hpp"

namespace tvmpc::sim {
namespace {

std::string ResolvePath(const std::string& yaml_path, const std::string& value) {
  const std::filesystem::path p(value);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(yaml_path).parent_path() / p).lexically_normal().string();
}

double Positive(const config::Node& node, const std::string& key) {
  const double v = node.Get<double>(key);
  node.Check(std::isfinite(v) && v > 0.0, key, "a positive number");
  return v;
}

double NonNegative(const config::Node& node, const std::string& key) {
  const double v = node.Get<double>(key);
  node.Check(std::isfinite(v) && v >= 0.0, key, "a non-negative number");
  return v;
}

Eigen::Vector3d Vec3(const config::Node& node, const std::string& key) {
  return node.GetVector(key, 3);
}

// Per-joint-kind triple (ab/ad, hip, knee) repeated for the four legs.
Eigen::Matrix<double, kNumJoints, 1> PerLeg(const config::Node& node, const std::string& key) {
  const Eigen::Vector3d v = node.GetVector(key, 3);
  node.Check(v.minCoeff() > 0.0, key, "three positive values (ab/ad, hip, knee)");
  Eigen::Matrix<double, kNumJoints, 1> out;
  for (int leg = 0; leg < 4; ++leg) out.segment<3>(3 * leg) = v;
  return out;
}

}  // namespace

SimConfig LoadSimConfig(const std::string& path, const std::vector<std::string>& sets) {
  const config::Node root = config::Node::LoadFile(path, sets);
  SimConfig c;
  c.urdf_file = ResolvePath(path, root.Get<std::string>("urdf_file"));
  c.terrain_file = ResolvePath(path, root.Get<std::string>("terrain_file"));
  c.gravity_m_s2 = NonNegative(root, "gravity_m_s2");
  c.noise_seed = static_cast<uint64_t>(root.Get<int>("noise_seed"));

  const config::Node time = root.Child("time");
  c.time.mode = time.GetEnum<TimeMode>("mode", {{"lockstep", TimeMode::kLockstep},
                                               {"realtime", TimeMode::kRealtime}});
  c.time.tick_s = Positive(time, "tick_s");
  time.Check(c.time.tick_s <= 0.01, "tick_s", "a tick of at most 0.01 s");
  c.time.lockstep_timeout_s = Positive(time, "lockstep_timeout_s");
  c.time.on_lockstep_timeout = time.GetEnum<LockstepTimeoutAction>(
      "on_lockstep_timeout",
      {{"exit", LockstepTimeoutAction::kExit}, {"damping", LockstepTimeoutAction::kDamping}});

  const config::Node integ = root.Child("integrator");
  c.integrator.method = integ.GetEnum<IntegratorMethod>(
      "method", {{"cpodes", IntegratorMethod::kCpodes},
                 {"runge_kutta_merson", IntegratorMethod::kRungeKuttaMerson},
                 {"runge_kutta_3", IntegratorMethod::kRungeKutta3},
                 {"runge_kutta_2", IntegratorMethod::kRungeKutta2},
                 {"explicit_euler", IntegratorMethod::kExplicitEuler},
                 {"semi_explicit_euler", IntegratorMethod::kSemiExplicitEuler},
                 {"semi_explicit_euler2", IntegratorMethod::kSemiExplicitEuler2},
                 {"verlet", IntegratorMethod::kVerlet}});
  c.integrator.accuracy = Positive(integ, "accuracy");
  c.integrator.fixed_step_s = integ.Has("fixed_step_s") ? NonNegative(integ, "fixed_step_s") : 0.0;
  const std::string integrator_problem = IntegratorConfigProblem(c.integrator, c.time.tick_s);
  integ.Check(integrator_problem.empty(), "fixed_step_s", integrator_problem);
  c.integrator.max_step_s = NonNegative(integ, "max_step_s");
  c.integrator.initial_step_s = NonNegative(integ, "initial_step_s");
  c.integrator.restart_on_command = integ.Get<bool>("restart_on_command");
  c.integrator.implicit_contact_damping =
      integ.Has("implicit_contact_damping") ? integ.Get<bool>("implicit_contact_damping") : true;

  const config::Node motor = root.Child("motor");
  c.motor.torque_limit_nm = PerLeg(motor, "torque_limit_nm");
  c.motor.max_speed_rad_s = PerLeg(motor, "max_speed_rad_s");
  c.motor.kp_max = Positive(motor, "kp_max_nm_rad");
  c.motor.kd_max = Positive(motor, "kd_max_nm_s_rad");
  c.motor.tau_ff_max_nm = Positive(motor, "tau_ff_max_nm");
  c.motor.damping_kd = NonNegative(motor, "damping_kd_nm_s_rad");
  c.command_timeout_s = Positive(motor, "command_timeout_s");
  c.command_blend_s = NonNegative(motor, "command_blend_s");
  motor.Check(c.command_blend_s <= c.time.tick_s, "command_blend_s", "a blend time no longer than time.tick_s");
  c.motor.coulomb_velocity_scale_rad_s = Positive(motor, "coulomb_velocity_scale_rad_s");

  const config::Node rotors = root.Child("rotors");
  c.rotors.enabled = rotors.Get<bool>("enabled");
  c.rotors.gear_ratio = Vec3(rotors, "gear_ratio");
  rotors.Check(c.rotors.gear_ratio.minCoeff() > 0.0, "gear_ratio", "three positive ratios (ab/ad, hip, knee)");
  c.rotors.spin_inertia_kg_m2 = Positive(rotors, "spin_inertia_kg_m2");
  c.rotors.transverse_inertia_kg_m2 = Positive(rotors, "transverse_inertia_kg_m2");

  const config::Node contact = root.Child("contact");
  c.contact.stiffness_n_per_m1_5 = Positive(contact, "stiffness_n_per_m1_5");
  c.contact.dissipation_s_per_m = NonNegative(contact, "dissipation_s_per_m");
  c.contact.tangential_stiffness_n_per_m = Positive(contact, "tangential_stiffness_n_per_m");
  c.contact.tangential_damping_n_s_per_m = NonNegative(contact, "tangential_damping_n_s_per_m");
  c.contact.slip_velocity_m_s = Positive(contact, "slip_velocity_m_s");
  c.geometry.knee_radius_m = NonNegative(contact, "knee_radius_m");
  c.geometry.box_corner_radius_m = Positive(contact, "box_corner_radius_m");

  const config::Node imu = root.Child("imu");
  c.imu.rpy_in_trunk_rad = Vec3(imu, "rpy_in_trunk_rad");
  c.imu.position_in_trunk_m = Vec3(imu, "position_in_trunk_m");
  c.imu.gyro_noise_std_rad_s = NonNegative(imu, "gyro_noise_std_rad_s");
  c.imu.gyro_bias_rad_s = Vec3(imu, "gyro_bias_rad_s");
  c.imu.accel_noise_std_m_s2 = NonNegative(imu, "accel_noise_std_m_s2");
  c.imu.accel_bias_m_s2 = Vec3(imu, "accel_bias_m_s2");
  c.imu.orientation_noise_std_rad = NonNegative(imu, "orientation_noise_std_rad");

  const config::Node enc = root.Child("encoders");
  c.encoders.q_noise_std_rad = NonNegative(enc, "q_noise_std_rad");
  c.encoders.dq_noise_std_rad_s = NonNegative(enc, "dq_noise_std_rad_s");

  const config::Node init = root.Child("initial");
  c.initial.pose = init.GetEnum<InitialPose>(
      "pose", {{"folded", InitialPose::kFolded}, {"standing", InitialPose::kStanding}});
  c.initial.position_xy_m = init.GetVector("position_xy_m", 2);
  c.initial.yaw_rad = init.Get<double>("yaw_rad");
  c.initial.standing_q_rad = Vec3(init, "standing_q_rad");
  c.initial.folded_q_rad = Vec3(init, "folded_q_rad");
  c.initial.clearance_m = NonNegative(init, "clearance_m");
  c.initial.align_to_terrain = init.Get<bool>("align_to_terrain");

  root.Finish();
  return c;
}

}  // namespace tvmpc::sim
