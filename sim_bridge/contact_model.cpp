#include "sim_bridge/contact_model.hpp"

#include <cmath>

namespace tvmpc::sim {

ContactForceResult EvaluateContactForce(const ContactKinematics& k, double friction,
                                        const ContactParams& p) {
  ContactForceResult r;
  if (!(k.depth_m > 0.0)) return r;
  const double d15 = k.depth_m * std::sqrt(k.depth_m);
  const double fn = p.stiffness_n_per_m1_5 * d15 * (1.0 + 1.5 * p.dissipation_s_per_m * k.damping_scale * k.depth_rate_m_s);
  r.in_contact = true;
  if (fn <= 0.0) return r;  // separating faster than the restitution allows: no pull
  r.normal_force_n = fn;
  Eigen::Vector3d ft;
  const double cap = friction * fn;
  if (k.anchored) {
    ft = -p.tangential_stiffness_n_per_m * k.stretch_W - p.tangential_damping_n_s_per_m * k.v_t_W;
  } else {
    const double speed = std::sqrt(k.v_t_W.squaredNorm() + p.slip_velocity_m_s * p.slip_velocity_m_s);
    ft = -cap * k.v_t_W / speed;
  }
  const double ft_norm = ft.norm();
  if (ft_norm > cap) {
    ft *= cap / ft_norm;
    r.sliding = true;
  }
  r.f_W = fn * k.normal_W + ft;
  return r;
}

double ImplicitDampingScale(double depth_m, double inverse_mass_per_kg, double step_s, const ContactParams& p) {
  if (!(depth_m > 0.0) || !(step_s > 0.0) || !(inverse_mass_per_kg > 0.0)) return 1.0;
  const double b = 1.5 * p.dissipation_s_per_m * p.stiffness_n_per_m1_5 * depth_m * std::sqrt(depth_m);
  const double x = step_s * b * inverse_mass_per_kg;
  return x < 1e-8 ? 1.0 : -std::expm1(-x) / x;
}

double ContactElasticEnergy(const ContactKinematics& k, const ContactParams& p) {
  if (!(k.depth_m > 0.0)) return 0.0;
  const double normal = p.stiffness_n_per_m1_5 * std::pow(k.depth_m, 2.5) / 2.5;
  const double tangential =
      k.anchored ? 0.5 * p.tangential_stiffness_n_per_m * k.stretch_W.squaredNorm() : 0.0;
  return normal + tangential;
}

Eigen::Vector3d UpdateAnchorStretch(const Eigen::Vector3d& stretch_W, double normal_force_n,
                                    double friction, const ContactParams& p) {
  if (!(normal_force_n > 0.0)) return Eigen::Vector3d::Zero();
  const double max_stretch = friction * normal_force_n / p.tangential_stiffness_n_per_m;
  const double len = stretch_W.norm();
  if (len <= max_stretch) return stretch_W;
  return stretch_W * (max_stretch / len);
}

}  // namespace tvmpc::sim
