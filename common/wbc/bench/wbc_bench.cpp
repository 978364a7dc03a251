// wbc_bench: time of one WBC step (dynamics + KinWBC + WBIC + swing-trajectory evaluation) on
// seeded random states, for all-stance (balance) and trot (two swing feet) commands. Prints
// median and p99 per case in microseconds (target: median <= 100 us). Thread CPU time and wall
// time are both shown, since the machine is shared.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "common/gait/swing_trajectory.hpp"
#include "common/wbc/whole_body_controller.hpp"

namespace {

double NowUs(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main() {
  using namespace tvmpc;
  model::RobotModelOptions options;
  options.joint_armature_kgm2 = model::kMiniCheetahRotorArmatureKgm2;
  const model::RobotModel model =
      model::LoadRobotModel(std::string(TVMPC_SOURCE_DIR) + "/configs/robot/mini_cheetah.urdf", options);
  wbc::WholeBodyController controller(model, wbc::WbcSettings{});
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int kSamples = 4000;
  std::printf("case        n     cpu median  cpu p99   wall median  wall p99   [us]\n");
  for (int pattern = 0; pattern < 2; ++pattern) {
    const bool trot = pattern == 1;
    std::vector<double> cpu, wall;
    std::array<gait::SwingTrajectory, 4> swing;
    for (int leg = 0; leg < 4; ++leg) {
      swing[static_cast<size_t>(leg)].Reset(Eigen::Vector3d(0.19, 0.1, 0.02), Eigen::Vector3d(0.25, 0.1, 0.02), 0.0,
                                            0.13, 0.06, Eigen::Vector3d::UnitZ());
    }
    int failures = 0;
    for (int i = 0; i < kSamples + 100; ++i) {
      model::ConfigVector q = model::NeutralConfiguration(Eigen::Vector3d(0, 0, 0.3), Eigen::Vector3d(0, -0.8, 1.6));
      model::VelocityVector v;
      for (int k = 7; k < model::kNq; ++k) q(k) += 0.2 * u(rng);
      const Eigen::Quaterniond quat(Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()));
      q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
      for (int k = 0; k < model::kNv; ++k) v(k) = 0.5 * u(rng);
      wbc::WbcCommand cmd;
      cmd.stance = trot ? std::array<bool, 4>{true, false, false, true} : std::array<bool, 4>{true, true, true, true};
      for (auto& f : cmd.force_W) f = Eigen::Vector3d(u(rng), u(rng), 45.0 + 10 * u(rng));
      cmd.body_position_W = Eigen::Vector3d(0, 0, 0.3);
      wbc::WbcOutput out;
      const double c0 = NowUs(CLOCK_THREAD_CPUTIME_ID), w0 = NowUs(CLOCK_MONOTONIC);
      for (int leg = 0; leg < 4; ++leg) {
        const auto l = static_cast<size_t>(leg);
        if (!cmd.stance[l]) swing[l].Evaluate(0.05, &cmd.foot_position_W[l], &cmd.foot_velocity_W[l], &cmd.foot_acceleration_W[l]);
      }
      failures += controller.Step(q, v, cmd, &out) != wbc::WbcStatus::kOk;
      const double c1 = NowUs(CLOCK_THREAD_CPUTIME_ID), w1 = NowUs(CLOCK_MONOTONIC);
      if (i >= 100) {
        cpu.push_back(c1 - c0);
        wall.push_back(w1 - w0);
      }
    }
    std::printf("%-10s %5d  %9.1f  %8.1f  %11.1f  %9.1f   (failures %d)\n", trot ? "trot" : "all-stance", kSamples,
                Percentile(cpu, 0.5), Percentile(cpu, 0.99), Percentile(wall, 0.5), Percentile(wall, 0.99), failures);
  }
  return 0;
}
