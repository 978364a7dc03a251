#include "common/mpc/heuristics.hpp"

#include <algorithm>
#include <cmath>

#include "common/math/plane_frame.hpp"

namespace tvmpc::mpc {
namespace {

State Pack(const Eigen::Vector3d& r, const Eigen::Vector3d& v, const Eigen::Vector3d& L2,
           const Eigen::Quaterniond& q) {
  State x;
  x << r, v, L2, q.w(), q.x(), q.y(), q.z();
  return x;
}

}  // namespace

double TerrainPlane::HeightAt(double x, double y) const {
  const Eigen::Vector3d n = normal();
  return point_world.z() - (n.x() * (x - point_world.x()) + n.y() * (y - point_world.y())) / n.z();
}

TerrainPlane TerrainPlane::FromNormal(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  TerrainPlane plane;
  plane.point_world = point;
  plane.rotation = math::PlaneRotation(normal);
  return plane;
}

TerrainPlane TerrainPlane::Tilted(double height_m, double roll_rad, double pitch_rad) {
  TerrainPlane plane;
  plane.point_world = Eigen::Vector3d(0, 0, height_m);
  plane.rotation = (Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
  return plane;
}

const TerrainPlane& VTerrain::PlaneAt(double x, double y) const {
  return sides[0].HeightAt(x, y) >= sides[1].HeightAt(x, y) ? sides[0] : sides[1];
}

double VTerrain::HeightAt(double x, double y) const {
  return std::max(sides[0].HeightAt(x, y), sides[1].HeightAt(x, y));
}

double HeadingYaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

Eigen::Quaterniond PlaneAlignedOrientation(const Eigen::Vector3d& normal, double yaw_rad,
                                           double roll_rad, double pitch_rad) {
  const Eigen::AngleAxisd yaw(yaw_rad, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d n_h =
      yaw.inverse() * normal.normalized();  // the normal in the heading frame
  const double plane_roll = -std::asin(std::clamp(n_h.y(), -1.0, 1.0));
  const double plane_pitch = std::atan2(n_h.x(), n_h.z());
  const Eigen::Quaterniond q = yaw * Eigen::AngleAxisd(plane_pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(plane_roll, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX());
  return q.normalized();
}

void WalkingHeuristic(const SrbmParams& params, const MeasuredState& now,
                      const LocomotionCommand& command, const TerrainPlane& ground,
                      BodyAlignment alignment, int horizon, double dt_s, Trajectory* out) {
  const Eigen::Vector3d n = ground.normal();
  const Eigen::Vector3d up = alignment == BodyAlignment::kPlane ? n : Eigen::Vector3d::UnitZ();
  Eigen::Vector3d r0 = now.position_world;
  r0 += (command.body_height_m - n.dot(r0 - ground.point_world)) * n;
  const Eigen::Vector3d v = command.velocity_world - command.velocity_world.dot(n) * n;
  const double yaw0 = HeadingYaw(now.orientation);
  const Eigen::Vector3d omega_cmd = command.yaw_rate_rad_s * up;
  Eigen::Quaterniond previous = now.orientation;
  for (int k = 0; k <= horizon; ++k) {
    const double t = k * dt_s;
    const Eigen::Vector3d r = r0 + t * v;
    Eigen::Quaterniond q = PlaneAlignedOrientation(up, yaw0 + t * command.yaw_rate_rad_s,
                                                   command.roll_rad, command.pitch_rad);
    if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();
    previous = q;
    Eigen::Vector3d L2 = params.mass_kg * r.cross(v);
    if (command.include_spin_momentum) {
      const Eigen::Matrix3d R = q.toRotationMatrix();
      L2 += R * params.inertia_body * R.transpose() * omega_cmd;
    }
    (*out)[k] = Pack(r, v, L2, q);
  }
}

void HoldPoseHeuristic(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                       int horizon, Trajectory* out) {
  for (int k = 0; k <= horizon; ++k) {
    (*out)[k] =
        Pack(position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), orientation.normalized());
  }
}

Eigen::Vector3d LeapVelocity(const SrbmParams& params, const LeapPlan& plan) {
  const double T = plan.landing_s - plan.lift_off_s;
  return (plan.target_position - plan.start_position - 0.5 * params.gravity_world * T * T) / T;
}

Eigen::Vector3d LeapAngularMomentum(const SrbmParams& params, const LeapPlan& plan) {
  const double T = plan.landing_s - plan.lift_off_s;
  const Eigen::Vector4d q0 = QuatToVector(plan.start_orientation.normalized());
  Eigen::Vector4d qf = QuatToVector(plan.target_orientation.normalized());
  if (qf.dot(q0) < 0) qf = -qf;
  const Eigen::Vector4d q_mid = (q0 + qf).normalized();
  const Eigen::Matrix3d R = RotationFromQuat(q_mid);
  const Eigen::Matrix<double, 4, 3> M =
      QuaternionRateMatrix(q_mid) * R * params.inertia_body.inverse() * R.transpose();
  // M has full column rank (Qᵀ Q = I/4, I(q)⁻¹ invertible): M⁺ = (MᵀM)⁻¹ Mᵀ.
  const Eigen::Matrix3d MtM = M.transpose() * M;
  return MtM.ldlt().solve(M.transpose() * ((qf - q0) / T));
}

void LeapHeuristic(const SrbmParams& params, const LeapPlan& plan, double time_since_trigger_s,
                   int horizon, double dt_s, Trajectory* out) {
  const double m = params.mass_kg;
  const Eigen::Vector3d& g = params.gravity_world;
  const Eigen::Vector3d v_h = LeapVelocity(params, plan);
  const Eigen::Vector3d L_h = LeapAngularMomentum(params, plan);
  const Eigen::Quaterniond q0 = plan.start_orientation.normalized();
  Eigen::Quaterniond qf = plan.target_orientation.normalized();
  if (qf.dot(q0) < 0) qf.coeffs() = -qf.coeffs();
  for (int k = 0; k <= horizon; ++k) {
    const double t = time_since_trigger_s + k * dt_s;
    if (t <= plan.lift_off_s) {
      (*out)[k] = Pack(plan.start_position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q0);
    } else if (t < plan.landing_s) {
      const double s = t - plan.lift_off_s;
      const Eigen::Vector3d r = plan.start_position + v_h * s + 0.5 * g * s * s;
      const Eigen::Vector3d v = v_h + g * s;
      Eigen::Quaterniond q;
      q.coeffs() = q0.coeffs() * (plan.landing_s - t) + qf.coeffs() * s;
      q.normalize();
      (*out)[k] = Pack(r, v, L_h + m * r.cross(v), q);
    } else {
      (*out)[k] = Pack(plan.target_position, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), qf);
    }
  }
}

}  // namespace tvmpc::mpc
