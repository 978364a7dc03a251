#include "common/wbc/tests/wbc_test_support.hpp"

namespace tvmpc::wbc::testing {

const model::RobotModel& TestModel() {
  static const model::RobotModel model = [] {
    model::RobotModelOptions options;
    options.joint_armature_kgm2 = model::kMiniCheetahRotorArmatureKgm2;
    return model::LoadRobotModel(std::string(TVMPC_SOURCE_DIR) + "/configs/robot/mini_cheetah.urdf", options);
  }();
  return model;
}

namespace {
Eigen::Quaterniond RandomTilt(std::mt19937& rng, double max_tilt_rad) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d axis(u(rng), u(rng), 0.0);
  if (axis.norm() < 1e-6) axis = Eigen::Vector3d::UnitX();
  const double tilt = max_tilt_rad * std::abs(u(rng));
  const double yaw = M_PI * u(rng);
  return Eigen::Quaterniond(Eigen::AngleAxisd(tilt, axis.normalized())) *
         Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}
}  // namespace

void RandomState(std::mt19937& rng, double max_tilt_rad, double joint_spread_rad, double velocity_scale,
                 model::ConfigVector* q, model::VelocityVector* v) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond quat = RandomTilt(rng, max_tilt_rad);
  q->setZero();
  q->segment<3>(0) = Eigen::Vector3d(u(rng), u(rng), 0.3 + 0.05 * u(rng));
  q->segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  const Eigen::Vector3d stand(0.0, -0.8, 1.6);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int k = 0; k < 3; ++k) q->coeffRef(7 + 3 * leg + k) = stand(k) + joint_spread_rad * u(rng);
  }
  for (int i = 0; i < kNv; ++i) v->coeffRef(i) = velocity_scale * u(rng);
}

Eigen::Matrix3d RandomPlane(std::mt19937& rng, double max_tilt_rad) {
  return RandomTilt(rng, max_tilt_rad).toRotationMatrix();
}

}  // namespace tvmpc::wbc::testing
