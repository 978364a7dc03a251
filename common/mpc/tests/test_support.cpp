#include "common/mpc/tests/test_support.hpp"

#include <cmath>
#include <random>

#include "common/math/friction_pyramid.hpp"
#include "common/mpc/srbm_integrator.hpp"

namespace tvmpc::mpc::testing {
namespace {

constexpr double kLongAgo = -1e9;

double TrotOffset(int leg) { return (leg == 0 || leg == 3) ? 0.0 : 0.5; }

}  // namespace

const std::array<Eigen::Vector3d, kNumLegs>& NominalFootOffsets() {
  static const std::array<Eigen::Vector3d, kNumLegs> offsets = {
      Eigen::Vector3d(0.19, -0.114, 0), Eigen::Vector3d(0.19, 0.114, 0),
      Eigen::Vector3d(-0.19, -0.114, 0), Eigen::Vector3d(-0.19, 0.114, 0)};
  return offsets;
}

Eigen::Vector3d RollPitchYaw(const Eigen::Vector4d& q) {
  const Eigen::Matrix3d R = RotationFromQuat(q);
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

TestGait::TestGait(const TestGaitSpec& spec) : spec_(spec) {
  if (!spec_.terrain) {
    spec_.terrain = [](const Eigen::Vector3d&, double) { return TerrainPlane(); };
  }
}

bool TestGait::InStance(int leg, double t) const {
  if (spec_.pattern == TestPattern::kTrot) {
    return std::fmod(t / spec_.period_s - TrotOffset(leg) + 2.0, 1.0) < 0.5;
  }
  return spec_.pattern == TestPattern::kStand || t < spec_.lift_off_s || t >= spec_.landing_s;
}

double TestGait::StanceStart(int leg, double t) const {
  switch (spec_.pattern) {
    case TestPattern::kStand:
      return kLongAgo;
    case TestPattern::kTrot: {
      const double phase = std::fmod(t / spec_.period_s - TrotOffset(leg) + 2.0, 1.0);
      return t - phase * spec_.period_s;
    }
    case TestPattern::kLeap:
      return t < spec_.lift_off_s ? kLongAgo : spec_.landing_s;
  }
  return kLongAgo;
}

Eigen::Vector3d TestGait::PredictFoothold(int leg, double t_mid, double t_now, const State& x_now,
                                          const FootholdCommand& command) const {
  Eigen::Vector3d body;
  Eigen::Matrix3d R;
  if (spec_.pattern == TestPattern::kLeap && t_mid >= spec_.landing_s) {
    body = spec_.leap_target_position;
    R = spec_.leap_target_orientation.normalized().toRotationMatrix();
  } else {
    const double dt = std::max(0.0, t_mid - t_now);
    body = x_now.segment<3>(kPos) + command.velocity_world * dt;
    const double yaw =
        HeadingYaw(VectorToQuat(x_now.segment<4>(kQuat))) + command.yaw_rate_rad_s * dt;
    R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (command.alignment == BodyAlignment::kPlane) {
      const TerrainPlane plane = spec_.terrain(body, t_mid);
      R = PlaneAlignedOrientation(plane.normal(), yaw, 0, 0).toRotationMatrix();
    }
  }
  Eigen::Vector3d foot = body + R * NominalFootOffsets()[leg];
  const TerrainPlane plane = spec_.terrain(foot, t_mid);
  foot.z() = plane.HeightAt(foot.x(), foot.y());
  return foot;
}

void TestGait::Fill(double t_now, const State& x_now, const FootholdCommand& command, int horizon,
                    double dt_s, HorizonSchedule* schedule) {
  const double stance_s = spec_.pattern == TestPattern::kTrot ? 0.5 * spec_.period_s : 1e9;
  auto midpoint = [&](double start) {
    return spec_.pattern == TestPattern::kLeap && start >= spec_.landing_s ? start
                                                                           : start + 0.5 * stance_s;
  };
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double t = t_now + 0.5 * dt_s;
    if (!InStance(leg, t)) {
      locked_[leg] = false;
      continue;
    }
    const double start = StanceStart(leg, t);
    if (!locked_[leg] || std::abs(locked_start_[leg] - start) > 1e-9) {
      locked_[leg] = true;
      locked_start_[leg] = start;
      locked_position_[leg] =
          PredictFoothold(leg, std::max(t_now, midpoint(start)), t_now, x_now, command);
    }
  }
  schedule->horizon = horizon;
  schedule->dt_s = dt_s;
  for (int k = 0; k < horizon; ++k) {
    const double t = t_now + (k + 0.5) * dt_s;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const bool stance = InStance(leg, t);
      schedule->in_contact[k][leg] = stance;
      schedule->mu[k][leg] = spec_.mu;
      schedule->fz_max_n[k][leg] = spec_.fz_max_n;
      Eigen::Vector3d foot;
      if (stance) {
        const double start = StanceStart(leg, t);
        foot = (locked_[leg] && std::abs(locked_start_[leg] - start) < 1e-9)
                   ? locked_position_[leg]
                   : PredictFoothold(leg, midpoint(start), t_now, x_now, command);
      } else {
        foot = PredictFoothold(leg, t, t_now, x_now, command);
      }
      schedule->foot_position_world[k][leg] = foot;
      schedule->plane_rotation[k][leg] = spec_.terrain(foot, t).rotation;
    }
  }
}

ClosedLoopLog RunClosedLoop(TvMpc* mpc, TestGait* gait, const FootholdCommand& command,
                            const State& x0, int steps, const HeuristicFiller& heuristic,
                            int substeps) {
  return RunClosedLoop(mpc, mpc->config().body, mpc->config().horizon, mpc->config().dt_s, gait,
                       command, x0, steps, heuristic, substeps);
}

ClosedLoopLog RunClosedLoop(Planner* mpc, const SrbmParams& params, int N, double dt,
                            TestGait* gait, const FootholdCommand& command, const State& x0,
                            int steps, const HeuristicFiller& heuristic, int substeps) {
  ClosedLoopLog log;
  State x = x0;
  PlannerInput input;
  PlannerOutput output;
  for (int step = 0; step < steps; ++step) {
    const double t = step * dt;
    input.restart = false;
    input.measured = MeasureSrbm(params, x);
    gait->Fill(t, x, command, N, dt, &input.schedule);
    heuristic(t, x, &input);
    log.time.push_back(t);
    log.state.push_back(x);
    if (mpc->Update(input, &output) != PlannerStatus::kOk) {
      ++log.failures;
      output.forces[0].setZero();
    }
    log.total_qp_iterations += output.qp_iterations;
    const Input& u = output.forces[0];
    log.force.push_back(u);
    log.predicted.push_back(output.predicted);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!input.schedule.in_contact[0][leg]) continue;
      const Eigen::Matrix3d& R = input.schedule.plane_rotation[0][leg];
      const Eigen::Vector3d p = R.transpose() * u.segment<3>(3 * leg);
      const double mu = input.schedule.mu[0][leg];
      // Outside the true Coulomb cone of the foot's plane, or outside the normal-force bounds.
      const double violation =
          std::max({math::CoulombConeViolation(R, mu, u.segment<3>(3 * leg)), -p.z(),
                    p.z() - input.schedule.fz_max_n[0][leg]});
      log.max_friction_violation_n = std::max(log.max_friction_violation_n, violation);
    }
    FootPositions feet = input.schedule.foot_position_world[0];
    x = IntegrateSrbm(params, x, u, feet, input.schedule.in_contact[0], dt, substeps);
    x.segment<4>(kQuat).normalize();
  }
  log.time.push_back(steps * dt);
  log.state.push_back(x);
  return log;
}

namespace {
TestGaitSpec TrotSpec() {
  TestGaitSpec spec;
  spec.pattern = TestPattern::kTrot;
  return spec;
}
}  // namespace

TrotDriver::TrotDriver(const SrbmParams& params, int horizon, double dt_s,
                       const Eigen::Vector3d& velocity_world, double yaw_rate_rad_s)
    : params_(params), horizon_(horizon), dt_s_(dt_s), gait_(TrotSpec()) {
  command_.velocity_world = velocity_world;
  command_.yaw_rate_rad_s = yaw_rate_rad_s;
  foothold_.velocity_world = velocity_world;
  foothold_.yaw_rate_rad_s = yaw_rate_rad_s;
  x_ = MakeState(params_, Eigen::Vector3d(0, 0, command_.body_height_m), Eigen::Vector3d::Zero(),
                 Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
}

void TrotDriver::Prepare(int step, PlannerInput* input) {
  input->restart = false;
  input->measured = MeasureSrbm(params_, x_);
  gait_.Fill(step * dt_s_, x_, foothold_, horizon_, dt_s_, &input->schedule);
  WalkingHeuristic(params_, input->measured, command_, TerrainPlane(), BodyAlignment::kLevel,
                   horizon_, dt_s_, &input->heuristic);
}

void TrotDriver::Advance(const PlannerInput& input, const PlannerOutput& output) {
  const Input u = output.status == PlannerStatus::kOk ? output.forces[0] : Input::Zero();
  x_ = IntegrateSrbm(params_, x_, u, input.schedule.foot_position_world[0],
                 input.schedule.in_contact[0], dt_s_, 4);
  x_.segment<4>(kQuat).normalize();
}

RandomQpFixture MakeRandomQpFixture(int horizon, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomQpFixture f;
  f.schedule.horizon = horizon;
  f.schedule.dt_s = 0.026;
  const Eigen::Quaterniond q0 =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  f.x0 = MakeState(f.params, Eigen::Vector3d(0, 0, 0.29), Eigen::Vector3d(0.5, 0, 0), q0,
                   Eigen::Vector3d(0.2, -0.1, 1.0));
  for (int k = 0; k < horizon; ++k) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      // A pattern with all-swing, partial and full stance steps.
      f.schedule.in_contact[k][leg] = ((k + leg) % 3) != 0;
      f.schedule.foot_position_world[k][leg] = Eigen::Vector3d(
          (leg < 2 ? 0.19 : -0.19) + 0.02 * k, (leg % 2 ? 0.11 : -0.11), 0.05 * u(rng));
      const Eigen::Vector3d n = Eigen::Vector3d(0.3 * u(rng), 0.3 * u(rng), 1).normalized();
      Eigen::Vector3d tx = (Eigen::Vector3d::UnitX() - n.x() * n).normalized();
      f.schedule.plane_rotation[k][leg].col(0) = tx;
      f.schedule.plane_rotation[k][leg].col(1) = n.cross(tx);
      f.schedule.plane_rotation[k][leg].col(2) = n;
      f.schedule.mu[k][leg] = 0.4 + 0.3 * u(rng);
      f.schedule.fz_max_n[k][leg] = 120;
    }
  }
  for (int leg = 0; leg < kNumLegs; ++leg) f.schedule.in_contact[1][leg] = false;  // a flight step
  for (int k = 0; k <= horizon; ++k) {
    f.x_lin[k] =
        MakeState(f.params, Eigen::Vector3d(0.013 * k, 0, 0.29), Eigen::Vector3d(0.5, 0, 0),
                  q0 * Eigen::Quaterniond(Eigen::AngleAxisd(0.02 * k, Eigen::Vector3d::UnitZ())),
                  Eigen::Vector3d(0, 0, 0.8));
    f.x_ref[k] = f.x_lin[k];
    f.x_ref[k].head<3>() += Eigen::Vector3d(0.01, -0.02, 0.01);
  }
  f.weights << 20, 20, 50, 1, 1, 1, 1, 1, 1, 200, 200, 200, 200;
  return f;
}

}  // namespace tvmpc::mpc::testing
