#include "services/wbc/plan_follower.hpp"

#include <cmath>

namespace tvmpc::wbc_service {
namespace {
Eigen::Quaterniond StateQuaternion(const Eigen::Matrix<double, 13, 1>& x) {
  return Eigen::Quaterniond(x(9), x(10), x(11), x(12)).normalized();
}
}  // namespace

PlanData::PlanData() {
  for (auto& step : force_W) {
    for (auto& f : step) f.setZero();
  }
  for (auto& x : predicted) {
    x.setZero();
    x(9) = 1.0;
  }
  for (auto& p : foothold_W) p.setZero();
  for (auto& R : plane_rotation) R.setIdentity();
}

bool PlanValid(const PlanData& plan) {
  if (plan.horizon < 1 || plan.horizon > kMaxPlanHorizon || !(plan.dt_s > 0.0) || !std::isfinite(plan.dt_s)) {
    return false;
  }
  for (int k = 0; k < plan.horizon; ++k) {
    for (const auto& f : plan.force_W[static_cast<size_t>(k)]) {
      if (!f.allFinite()) return false;
    }
  }
  for (int k = 0; k <= plan.horizon; ++k) {
    const auto& x = plan.predicted[static_cast<size_t>(k)];
    if (!x.allFinite() || x.tail<4>().norm() < 0.5) return false;
  }
  for (int leg = 0; leg < kPlanLegs; ++leg) {
    const auto l = static_cast<size_t>(leg);
    if (!plan.foothold_W[l].allFinite() || !plan.plane_rotation[l].allFinite() ||
        !std::isfinite(plan.swing_duration_s[l])) {
      return false;
    }
  }
  return true;
}

bool SamplePlan(const PlanData& plan, double elapsed_s, PlanSample* s) {
  if (plan.horizon < 1 || !(plan.dt_s > 0.0) || !(elapsed_s >= 0.0)) return false;
  const double steps = elapsed_s / plan.dt_s;
  if (steps >= plan.horizon) return false;
  const int i = static_cast<int>(std::floor(steps));
  const double a = steps - i;
  const auto& x0 = plan.predicted[static_cast<size_t>(i)];
  const auto& x1 = plan.predicted[static_cast<size_t>(i + 1)];
  s->step = i;
  s->force_W = plan.force_W[static_cast<size_t>(i)];
  s->stance = plan.stance[static_cast<size_t>(i)];
  s->position_W = (1.0 - a) * x0.head<3>() + a * x1.head<3>();
  s->velocity_W = (1.0 - a) * x0.segment<3>(3) + a * x1.segment<3>(3);
  s->acceleration_W = (x1.segment<3>(3) - x0.segment<3>(3)) / plan.dt_s;
  const Eigen::Quaterniond q0 = StateQuaternion(x0);
  Eigen::Quaterniond q1 = StateQuaternion(x1);
  if (q0.dot(q1) < 0.0) q1.coeffs() = -q1.coeffs();
  s->orientation = q0.slerp(a, q1);
  const Eigen::AngleAxisd step_rotation(q1 * q0.conjugate());  // world-frame rotation over one step
  s->omega_W = step_rotation.axis() * (step_rotation.angle() / plan.dt_s);
  return true;
}

}  // namespace tvmpc::wbc_service
