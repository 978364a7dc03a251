// estimator_bench: time of one EstimatorCore::Step (orientation, 4 leg kinematics, 18-state Kalman
// predict+update with 28 measurements, contact trust, plane fit) on a trotting-like input, with the
// real URDF model. Prints median / p90 / p99 / max per step in µs (thread CPU time). Figures only.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/model/robot_model.hpp"
#include "services/state_estimator/estimator_config.hpp"
#include "services/state_estimator/estimator_core.hpp"

namespace {
double CpuNowUs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace tvmpc;
  const std::string source = argc > 1 ? argv[1] : TVMPC_SOURCE_DIR;
  const estimator::EstimatorConfig cfg = estimator::LoadEstimatorConfig(source + "/configs/state_estimator.yaml");
  const model::RobotModel robot = model::LoadRobotModel(cfg.robot_model);
  estimator::EstimatorCore core(robot, cfg);
  estimator::EstimatorInputs in;
  estimator::BodyEstimate out;
  in.has_plan_timing = true;
  in.plan_timing.stance_duration_s = {0.13, 0.13, 0.13, 0.13};
  in.plan_timing.swing_duration_s = {0.13, 0.13, 0.13, 0.13};
  in.plan_timing.in_swing = {false, true, true, false};
  const int steps = 20000;
  std::vector<double> times;
  times.reserve(steps);
  for (int k = 0; k < steps; ++k) {
    const double t = k * 0.002;
    in.tick = static_cast<uint64_t>(k);
    in.stamp_ns = static_cast<uint64_t>(k) * 2'000'000ull;
    in.plan_tick = (in.tick / 13) * 13;
    for (int leg = 0; leg < 4; ++leg) {
      in.q[3 * leg] = 0.05 * std::sin(3 * t + leg);
      in.q[3 * leg + 1] = -0.8 + 0.2 * std::sin(6 * t + leg);
      in.q[3 * leg + 2] = 1.6 + 0.3 * std::cos(6 * t + leg);
      in.dq[3 * leg + 1] = 1.2 * std::cos(6 * t + leg);
      in.plan_timing.phase[leg] = std::fmod(t / 0.13 + 0.5 * leg, 1.0);
    }
    in.imu.q_WI = Eigen::Quaterniond(Eigen::AngleAxisd(0.02 * std::sin(t), Eigen::Vector3d::UnitX()));
    in.imu.gyro_I = Eigen::Vector3d(0.02 * std::cos(t), 0, 0.1);
    in.imu.accel_I = Eigen::Vector3d(0.1 * std::sin(5 * t), 0, 9.81);
    const double t0 = CpuNowUs();
    core.Step(in, &out);
    times.push_back(CpuNowUs() - t0);
  }
  std::vector<double> warm(times.begin() + 100, times.end());
  std::sort(warm.begin(), warm.end());
  auto pct = [&](double p) { return warm[static_cast<size_t>(p * static_cast<double>(warm.size() - 1))]; };
  std::printf("estimator step (%zu steps, thread CPU time): median %.2f us, p90 %.2f us, p99 %.2f us, max %.2f us\n",
              warm.size(), pct(0.5), pct(0.9), pct(0.99), warm.back());
  return 0;
}
