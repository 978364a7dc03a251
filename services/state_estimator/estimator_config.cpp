#include "services/state_estimator/estimator_config.hpp"

#include "common/config/yaml_config.hpp"

namespace tvmpc::estimator {

EstimatorConfig LoadEstimatorConfig(const std::string& path, const std::vector<std::string>& sets) {
  const auto root = config::Node::LoadFile(path, sets);
  EstimatorConfig cfg;
  cfg.robot_model = model::ReadRobotModelConfig(root.Child("robot_model"));
  cfg.tick_s = root.Get<double>("tick_s");
  root.Check(cfg.tick_s > 0 && cfg.tick_s <= 0.01, "tick_s", "a tick in (0, 0.01] s");

  const auto imu = root.Child("imu");
  const Eigen::VectorXd rpy = imu.GetVector("mount_rpy_rad", 3);
  cfg.R_BI = (Eigen::AngleAxisd(rpy(2), Eigen::Vector3d::UnitZ()) *
              Eigen::AngleAxisd(rpy(1), Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(rpy(0), Eigen::Vector3d::UnitX()))
                 .toRotationMatrix();
  cfg.remove_initial_yaw = imu.Get<bool>("remove_initial_yaw");

  const auto kf = root.Child("kalman");
  auto positive = [&kf](const char* key) {
    const double v = kf.Get<double>(key);
    kf.Check(v > 0, key, "a positive number");
    return v;
  };
  cfg.kalman.process_noise_position = positive("process_noise_position");
  cfg.kalman.process_noise_velocity = positive("process_noise_velocity");
  cfg.kalman.process_noise_foot = positive("process_noise_foot");
  cfg.kalman.sensor_noise_foot_position = positive("sensor_noise_foot_position");
  cfg.kalman.sensor_noise_foot_velocity = positive("sensor_noise_foot_velocity");
  cfg.kalman.sensor_noise_foot_height = positive("sensor_noise_foot_height");
  cfg.kalman.high_suspect_number = positive("high_suspect_number");
  cfg.kalman.use_foot_height = kf.Get<bool>("use_foot_height");
  cfg.kalman.ground_height_m = kf.Get<double>("ground_height_m");
  cfg.kalman.initial_position_variance = positive("initial_position_variance");
  cfg.kalman.initial_velocity_variance = positive("initial_velocity_variance");
  cfg.kalman.initial_foot_variance = positive("initial_foot_variance");

  const auto contact = root.Child("contact");
  cfg.contact_ramp_fraction = contact.Get<double>("ramp_fraction");
  contact.Check(cfg.contact_ramp_fraction >= 0 && cfg.contact_ramp_fraction < 0.5, "ramp_fraction",
                "a fraction in [0, 0.5)");
  cfg.plan_timeout_s = contact.Get<double>("plan_timeout_s");
  contact.Check(cfg.plan_timeout_s > 0, "plan_timeout_s", "a positive time");
  cfg.stance_trust_threshold = contact.Get<double>("stance_trust_threshold");
  contact.Check(cfg.stance_trust_threshold > 0 && cfg.stance_trust_threshold <= 1, "stance_trust_threshold",
                "a trust in (0, 1]");

  const auto plane = root.Child("plane_fit");
  cfg.plane_fit.points_per_leg = plane.Get<int>("points_per_leg");
  plane.Check(cfg.plane_fit.points_per_leg >= 1 &&
                  cfg.plane_fit.points_per_leg <= estimation::PlaneFit::kMaxPointsPerLeg,
              "points_per_leg", "an integer in [1, 8]");
  cfg.plane_fit.min_spacing_m = plane.Get<double>("min_spacing_m");
  cfg.plane_fit.residual_scale_m = plane.Get<double>("residual_scale_m");
  cfg.plane_fit.spread_scale_m = plane.Get<double>("spread_scale_m");
  plane.Check(cfg.plane_fit.residual_scale_m > 0, "residual_scale_m", "a positive length");
  plane.Check(cfg.plane_fit.spread_scale_m > 0, "spread_scale_m", "a positive length");

  cfg.stale_timeout_s = root.Get<double>("stale_timeout_s");
  root.Check(cfg.stale_timeout_s > 0, "stale_timeout_s", "a positive time");
  root.Finish();
  return cfg;
}

}  // namespace tvmpc::estimator
