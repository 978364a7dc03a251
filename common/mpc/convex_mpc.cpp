#include "common/mpc/convex_mpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace tvmpc::mpc {

namespace {

constexpr int kN = kConvexStateSize;
constexpr int kTh = 0;  // Θ block
constexpr int kP = 3;   // p block
constexpr int kW = 6;   // ω block
constexpr int kV = 9;   // v block
constexpr int kPyramidRows = 4;  // rows per stance foot (f_z bounds are variable bounds)
constexpr double kPi = 3.14159265358979323846;

using Matrix12 = Eigen::Matrix<double, kN, kN>;
using InputBlock = Eigen::Matrix<double, kN, Eigen::Dynamic, 0, kN, kInputSize>;  // stance columns of Bd, no heap

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

double WrapToPi(double a) { return std::remainder(a, 2.0 * kPi); }

// v scaled down to at most `limit` in norm.
Eigen::Vector2d ClampNorm(const Eigen::Vector2d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector2d(v * (limit / n)) : v;
}

qp::Settings SolverSettings(const ConvexMpcConfig& config) {
  qp::Settings s;
  s.max_iterations = config.qp_max_iterations;
  return s;
}

}  // namespace

// Scratch of one update, sized for the largest horizon at construction.
struct ConvexMpc::Scratch {
  // QP storage by number of stance feet over the horizon (n = 3k variables, m = 4k rows); a size is allocated the
  // first time it is met and reused afterwards.
  std::array<qp::Problem, kNumLegs * kMaxHorizon + 1> problems;
  std::array<InputBlock, kMaxHorizon> bd;
  std::array<int, kMaxHorizon + 1> var_offset{};
  std::array<ConvexState, kMaxHorizon + 1> reference{};
  std::array<ConvexState, kMaxHorizon + 1> free_response{};
  std::array<ConvexState, kMaxHorizon + 1> costate{};
  std::array<Matrix12, kMaxHorizon + 1> cost_to_go{};
  std::array<ConvexState, kMaxHorizon + 1> rollout{};
  InputBlock carry;
};

void ValidateConvexMpcConfig(const ConvexMpcConfig& c) {
  auto fail = [](const std::string& field, const std::string& expected) {
    throw std::invalid_argument("ConvexMpcConfig." + field + ": expected " + expected);
  };
  if (c.horizon < 2 || c.horizon > kMaxHorizon) fail("horizon", "2.." + std::to_string(kMaxHorizon));
  if (!(c.dt_s > 0)) fail("dt_s", "> 0");
  if (!(c.body.mass_kg > 0)) fail("body.mass_kg", "> 0");
  const Eigen::Matrix3d& I = c.body.inertia_body;
  if (!I.allFinite() || (I - I.transpose()).norm() > 1e-12 * (1.0 + I.norm()) ||
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues().minCoeff() <= 0) {
    fail("body.inertia_body", "a symmetric positive definite matrix");
  }
  if (!c.state_weights.allFinite() || c.state_weights.minCoeff() < 0) fail("state_weights", "12 values >= 0");
  if (!(c.force_weight > 0) || !std::isfinite(c.force_weight)) fail("force_weight", "> 0");
  if (c.qp_max_iterations < 1) fail("qp_max_iterations", ">= 1");
  auto non_negative = [&](double v, const char* field) {
    if (!(v >= 0) || !std::isfinite(v)) fail(field, "a finite number >= 0");
  };
  non_negative(c.max_position_error_m, "max_position_error_m");
  non_negative(c.max_yaw_error_rad, "max_yaw_error_rad");
  non_negative(c.tilt_integral_gain_per_s, "tilt_integral_gain_per_s");
  non_negative(c.max_tilt_compensation_rad, "max_tilt_compensation_rad");
}

ConvexMpcConfig LoadConvexMpcConfig(const config::Node& node, int horizon, double dt_s, const SrbmParams& body) {
  ConvexMpcConfig c;
  c.horizon = horizon;
  c.dt_s = dt_s;
  c.body = body;
  if (node.Has("state_weights")) c.state_weights = node.GetVector("state_weights", kN);
  c.force_weight = node.GetOr<double>("force_weight", c.force_weight);
  c.qp_max_iterations = node.GetOr<int>("qp_max_iterations", c.qp_max_iterations);
  c.max_position_error_m = node.GetOr<double>("max_position_error_m", c.max_position_error_m);
  c.max_yaw_error_rad = node.GetOr<double>("max_yaw_error_rad", c.max_yaw_error_rad);
  c.tilt_integral_gain_per_s = node.GetOr<double>("tilt_integral_gain_per_s", c.tilt_integral_gain_per_s);
  c.max_tilt_compensation_rad = node.GetOr<double>("max_tilt_compensation_rad", c.max_tilt_compensation_rad);
  node.Check(c.state_weights.minCoeff() >= 0, "state_weights", "12 weights >= 0");
  node.Check(c.force_weight > 0, "force_weight", "a positive number");
  node.Check(c.qp_max_iterations >= 1, "qp_max_iterations", "an integer >= 1");
  node.Check(c.max_position_error_m >= 0, "max_position_error_m", "a number >= 0");
  node.Check(c.max_yaw_error_rad >= 0, "max_yaw_error_rad", "a number >= 0");
  node.Check(c.tilt_integral_gain_per_s >= 0, "tilt_integral_gain_per_s", "a number >= 0");
  node.Check(c.max_tilt_compensation_rad >= 0, "max_tilt_compensation_rad", "a number >= 0");
  node.Finish();
  try {
    ValidateConvexMpcConfig(c);
  } catch (const std::invalid_argument& e) {
    node.Fail("", e.what());
  }
  return c;
}

Eigen::Vector3d EulerZyxFromQuaternion(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

Eigen::Quaterniond QuaternionFromEulerZyx(const Eigen::Vector3d& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()));
}

ConvexState ToConvexState(const SrbmParams& body, const State& x) {
  ConvexState out;
  out.segment<3>(kTh) = EulerZyxFromQuaternion(VectorToQuat(x.segment<4>(kQuat)));
  out.segment<3>(kP) = x.segment<3>(kPos);
  out.segment<3>(kW) = AngularVelocityWorld(body, x);
  out.segment<3>(kV) = x.segment<3>(kVel);
  return out;
}

State FromConvexState(const SrbmParams& body, const ConvexState& x) {
  return MakeState(body, x.segment<3>(kP), x.segment<3>(kV), QuaternionFromEulerZyx(x.segment<3>(kTh)),
                   x.segment<3>(kW));
}

ConvexMpc::ConvexMpc(const ConvexMpcConfig& config)
    : config_((ValidateConvexMpcConfig(config), config)),
      solver_(kInputSize * config.horizon, kPyramidRows * kNumLegs * config.horizon, SolverSettings(config)),
      scratch_(std::make_unique<Scratch>()) {
  const int max_n = kInputSize * config_.horizon;
  const int max_m = kPyramidRows * kNumLegs * config_.horizon;
  result_.x.setZero(max_n);
  result_.z.setZero(max_n);
  result_.y.setZero(max_m);
  for (auto& b : scratch_->bd) b.resize(kN, kInputSize);
  scratch_->carry.resize(kN, kInputSize);
}

ConvexMpc::~ConvexMpc() = default;

void ConvexMpc::UpdateReferenceFeedback(bool restart, bool integrate_tilt, const ConvexState& x0) {
  Scratch& s = *scratch_;
  const int N = config_.horizon;
  const double dt = config_.dt_s;
  const ConvexState& start = s.reference[0];
  if (restart || !have_reference_state_) {
    desired_position_ = start.segment<2>(kP);
    desired_yaw_ = start(kTh + 2);
    tilt_compensation_.setZero();
    have_reference_state_ = true;
  } else {
    // One MPC period since the last update (the planner's period equals dt_s).
    desired_position_ += dt * start.segment<2>(kV);
    desired_yaw_ += s.reference[1](kTh + 2) - start(kTh + 2);  // the reference's yaw advance over one step
    const Eigen::Vector2d tilt_error = start.segment<2>(kTh) - x0.segment<2>(kTh);
    if (integrate_tilt) tilt_compensation_ += config_.tilt_integral_gain_per_s * dt * tilt_error;
  }
  const double tilt_limit = config_.tilt_integral_gain_per_s > 0 ? config_.max_tilt_compensation_rad : 0.0;
  tilt_compensation_ = tilt_compensation_.cwiseMax(-tilt_limit).cwiseMin(tilt_limit);
  position_offset_ = ClampNorm(desired_position_ - start.segment<2>(kP), config_.max_position_error_m);
  desired_position_ = start.segment<2>(kP) + position_offset_;
  yaw_offset_ = std::clamp(WrapToPi(desired_yaw_ - start(kTh + 2)), -config_.max_yaw_error_rad,
                           config_.max_yaw_error_rad);
  desired_yaw_ = start(kTh + 2) + yaw_offset_;
  for (int i = 1; i <= N; ++i) {
    ConvexState& r = s.reference[static_cast<size_t>(i)];
    r.segment<2>(kP) += position_offset_;
    r(kTh + 2) += yaw_offset_;
    r.segment<2>(kTh) += tilt_compensation_;
  }
}

PlannerStatus ConvexMpc::Update(const PlannerInput& input, PlannerOutput* output) {
  const auto t_start = std::chrono::steady_clock::now();
  Scratch& s = *scratch_;
  const int N = config_.horizon;
  const double dt = config_.dt_s;
  const HorizonSchedule& sched = input.schedule;
  const SrbmParams& body = config_.body;

  output->horizon = N;
  output->qp_iterations = 0;
  for (int k = 0; k < N; ++k) output->forces[static_cast<size_t>(k)].setZero();
  const MeasuredState& m = input.measured;
  output->predicted[0] = MakeState(body, m.position_world, m.velocity_world, m.orientation, m.omega_world);
  auto finish = [&](PlannerStatus status) {
    output->status = status;
    output->solve_time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t_start).count();
    return status;
  };

  // Input checks.
  bool valid = sched.horizon == N && std::abs(sched.dt_s - dt) <= 1e-9 && output->predicted[0].allFinite();
  int stance_feet = 0;
  for (int k = 0; valid && k < N; ++k) {
    const auto ks = static_cast<size_t>(k);
    s.var_offset[ks] = 3 * stance_feet;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto l = static_cast<size_t>(leg);
      if (!sched.in_contact[ks][l]) continue;
      ++stance_feet;
      valid = valid && sched.mu[ks][l] > 0 && sched.fz_max_n[ks][l] > 0 &&
              sched.foot_position_world[ks][l].allFinite();
    }
  }
  for (int k = 0; valid && k <= N; ++k) valid = input.heuristic[static_cast<size_t>(k)].allFinite();
  if (!valid) {
    have_reference_state_ = false;
    return finish(PlannerStatus::kInvalidInput);
  }
  s.var_offset[static_cast<size_t>(N)] = 3 * stance_feet;

  // Initial state and reference (yaw unwrapped from the measured yaw); reference[0] is the heuristic's start.
  ConvexState x0;
  x0.segment<3>(kTh) = EulerZyxFromQuaternion(m.orientation);
  x0.segment<3>(kP) = m.position_world;
  x0.segment<3>(kW) = m.omega_world;
  x0.segment<3>(kV) = m.velocity_world;
  double previous_yaw = x0(kTh + 2);
  for (int i = 0; i <= N; ++i) {
    ConvexState& r = s.reference[static_cast<size_t>(i)];
    r = ToConvexState(body, input.heuristic[static_cast<size_t>(i)]);
    r(kTh + 2) = previous_yaw + WrapToPi(r(kTh + 2) - previous_yaw);
    previous_yaw = r(kTh + 2);
  }
  bool any_swing = false;
  for (int k = 0; k < N; ++k) {
    for (bool c : sched.in_contact[static_cast<size_t>(k)]) any_swing = any_swing || !c;
  }
  UpdateReferenceFeedback(input.restart, any_swing, x0);

  // Yaw-only model held over the horizon; exact ZOH (A² = 0).
  const double yaw = x0(kTh + 2);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d inertia_world_inv = Rz * body.inertia_body.inverse() * Rz.transpose();
  Matrix12 Ad = Matrix12::Identity();
  Ad.block<3, 3>(kTh, kW) = Rz.transpose() * dt;
  Ad.block<3, 3>(kP, kV) = Eigen::Matrix3d::Identity() * dt;
  ConvexState cd = ConvexState::Zero();
  cd.segment<3>(kV) = body.gravity_world * dt;
  cd.segment<3>(kP) = body.gravity_world * (0.5 * dt * dt);

  for (int k = 0; k < N; ++k) {
    const auto ks = static_cast<size_t>(k);
    InputBlock& bd = s.bd[ks];
    const int cols = s.var_offset[ks + 1] - s.var_offset[ks];
    bd.resize(kN, cols);
    const Eigen::Vector3d com =
        k == 0 ? m.position_world : Eigen::Vector3d(input.heuristic[ks].segment<3>(kPos));
    int c = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto l = static_cast<size_t>(leg);
      if (!sched.in_contact[ks][l]) continue;
      const Eigen::Matrix3d omega_rows = inertia_world_inv * Skew(sched.foot_position_world[ks][l] - com);
      const Eigen::Matrix3d v_rows = Eigen::Matrix3d::Identity() / body.mass_kg;
      auto block = bd.middleCols<3>(c);
      block.setZero();
      block.middleRows<3>(kW) = omega_rows * dt;
      block.middleRows<3>(kV) = v_rows * dt;
      block.middleRows<3>(kTh) = Rz.transpose() * omega_rows * (0.5 * dt * dt);
      block.middleRows<3>(kP) = v_rows * (0.5 * dt * dt);
      c += 3;
    }
  }

  // QP storage for this size.
  const int n = 3 * stance_feet;
  const int rows = kPyramidRows * stance_feet;
  qp::Problem& problem = s.problems[static_cast<size_t>(stance_feet)];
  if (problem.num_variables() != n || problem.num_constraints() != rows) problem.Resize(n, rows);
  last_problem_ = &problem;

  // Free response and tracking errors; gradient by the costate recursion λ_m = Q e_m + Adᵀ λ_{m+1}.
  const auto Q = config_.state_weights.asDiagonal();
  s.free_response[0] = x0;
  for (int i = 0; i < N; ++i) {
    s.free_response[static_cast<size_t>(i + 1)] = Ad * s.free_response[static_cast<size_t>(i)] + cd;
  }
  s.costate[static_cast<size_t>(N)] =
      Q * (s.free_response[static_cast<size_t>(N)] - s.reference[static_cast<size_t>(N)]);
  s.cost_to_go[static_cast<size_t>(N)] = config_.state_weights.asDiagonal();
  for (int i = N - 1; i >= 1; --i) {
    const auto is = static_cast<size_t>(i);
    s.costate[is] = Q * (s.free_response[is] - s.reference[is]) + Ad.transpose() * s.costate[is + 1];
    s.cost_to_go[is] = Ad.transpose() * s.cost_to_go[is + 1] * Ad;
    s.cost_to_go[is].diagonal() += config_.state_weights;
  }
  // Hessian blocks H_jk = Bd_jᵀ (Ad^{k−j})ᵀ P_{k+1} Bd_k for j ≤ k.
  for (int k = 0; k < N; ++k) {
    const auto ks = static_cast<size_t>(k);
    const int ck = s.var_offset[ks + 1] - s.var_offset[ks];
    if (ck == 0) continue;
    problem.g.segment(s.var_offset[ks], ck) = 2.0 * s.bd[ks].transpose() * s.costate[ks + 1];
    s.carry.resize(kN, ck);
    s.carry.noalias() = s.cost_to_go[ks + 1] * s.bd[ks];
    for (int j = k; j >= 0; --j) {
      const auto js = static_cast<size_t>(j);
      const int cj = s.var_offset[js + 1] - s.var_offset[js];
      if (cj > 0) {
        auto hjk = problem.H.block(s.var_offset[js], s.var_offset[ks], cj, ck);
        hjk.noalias() = 2.0 * s.bd[js].transpose() * s.carry;
        if (j != k) problem.H.block(s.var_offset[ks], s.var_offset[js], ck, cj) = hjk.transpose();
      }
      if (j > 0) s.carry = Ad.transpose() * s.carry;
    }
  }
  problem.H.diagonal().array() += 2.0 * config_.force_weight;

  // World-z friction pyramid rows and normal-force bounds.
  int foot = 0;
  for (int k = 0; k < N; ++k) {
    const auto ks = static_cast<size_t>(k);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto l = static_cast<size_t>(leg);
      if (!sched.in_contact[ks][l]) continue;
      const double mu = sched.mu[ks][l];
      const int v = 3 * foot;
      const int r = kPyramidRows * foot;
      auto a = problem.A.block<kPyramidRows, 3>(r, v);
      a << 1, 0, -mu, 1, 0, mu, 0, 1, -mu, 0, 1, mu;
      problem.lbA.segment<kPyramidRows>(r) << -qp::kInfinity, 0, -qp::kInfinity, 0;
      problem.ubA.segment<kPyramidRows>(r) << 0, qp::kInfinity, 0, qp::kInfinity;
      problem.lb.segment<3>(v) << -qp::kInfinity, -qp::kInfinity, 0;
      problem.ub.segment<3>(v) << qp::kInfinity, qp::kInfinity, sched.fz_max_n[ks][l];
      ++foot;
    }
  }

  // Solve (a horizon with no stance foot has nothing to optimize).
  if (n > 0) {
    const qp::Status qs = solver_.Solve(problem, &result_);
    output->qp_iterations = result_.iterations;
    if (qs != qp::Status::kOptimal) {
      have_reference_state_ = false;
      return finish(PlannerStatus::kQpFailed);
    }
  }

  // Forces per step and the predicted trajectory.
  s.rollout[0] = x0;
  for (int k = 0; k < N; ++k) {
    const auto ks = static_cast<size_t>(k);
    const int ck = s.var_offset[ks + 1] - s.var_offset[ks];
    ConvexState next = Ad * s.rollout[ks] + cd;
    if (ck > 0) next.noalias() += s.bd[ks] * result_.x.segment(s.var_offset[ks], ck);
    s.rollout[ks + 1] = next;
    int c = s.var_offset[ks];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!sched.in_contact[ks][static_cast<size_t>(leg)]) continue;
      output->forces[ks].segment<3>(3 * leg) = result_.x.segment<3>(c);
      c += 3;
    }
    output->predicted[ks + 1] = FromConvexState(body, s.rollout[ks + 1]);
  }
  return finish(PlannerStatus::kOk);
}

}  // namespace tvmpc::mpc
