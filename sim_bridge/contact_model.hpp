#pragma once
// Compliant point-contact force law used by the simulator for every (sphere, terrain surface) pair.
//
// Normal: Hunt-Crossley  f_n = k d^1.5 (1 + 1.5 c d_dot), clamped at >= 0, and exactly 0 when d <= 0
//   (d = penetration depth [m], d_dot = penetration rate [m/s]).
// Tangential ("bristle"/anchor model, gives true stiction — no creep on a slope the feet should hold):
//   anchored:   f_t = -k_t s - b_t v_t   (s = tangential displacement of the sphere's material point from
//               the anchor, v_t = tangential velocity of that point)
//   unanchored (first instant of a touchdown, before the simulator anchors the pair at the next tick):
//               f_t = -mu f_n v_t / sqrt(|v_t|^2 + v_s^2)
//   then |f_t| is capped at mu f_n; when the cap is active the pair is sliding and the simulator moves the
//   anchor so that the spring stays at the cap (slip), see UpdateAnchorStretch().
// Implicit damping (fixed-step integration only): the normal damper b = 1.5 c k d^1.5 acts on the foot's small
//   effective mass m along the normal, and an explicit velocity update is unstable once x = h b / m > 2. The
//   damping term is then multiplied by damping_scale = (1 - e^-x) / x, with which one explicit step of the damper
//   is its exact decay e^-x; 1 (the plain law) when h = 0 or m is unknown. See ImplicitDampingScale().
// Units: N, m, s. Frames: all vectors in world W. Allocation-free, never throws.
#include <Eigen/Dense>

namespace tvmpc::sim {

struct ContactParams {
  double stiffness_n_per_m1_5 = 1.0e6;        // Hunt-Crossley k
  double dissipation_s_per_m = 2.0;           // Hunt-Crossley c
  double tangential_stiffness_n_per_m = 2.0e4;  // bristle spring k_t
  double tangential_damping_n_s_per_m = 20.0;   // bristle damper b_t
  double slip_velocity_m_s = 0.01;            // v_s of the unanchored regularised Coulomb law
};

struct ContactKinematics {
  double depth_m = 0.0;        // > 0 penetrating
  double depth_rate_m_s = 0.0; // d(depth)/dt
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d v_t_W = Eigen::Vector3d::Zero();      // tangential velocity of the contact point
  Eigen::Vector3d stretch_W = Eigen::Vector3d::Zero();  // tangential bristle displacement (anchored only)
  bool anchored = false;
  double damping_scale = 1.0;  // multiplies the Hunt-Crossley damping term (ImplicitDampingScale)
};

struct ContactForceResult {
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // force of the surface on the sphere
  double normal_force_n = 0.0;
  bool in_contact = false;
  bool sliding = false;  // friction cap active
};

ContactForceResult EvaluateContactForce(const ContactKinematics& k, double friction,
                                        const ContactParams& p);

// Factor of the normal damping term for a fixed integration step h [s] and the inverse effective mass of the
// contact point along the normal [1/kg] (n^T J M^-1 J^T n): (1 - e^-x) / x, x = h b inverse_mass, b = 1.5 c k d^1.5.
// Returns 1 when not penetrating, h <= 0 or inverse_mass <= 0.
double ImplicitDampingScale(double depth_m, double inverse_mass_per_kg, double step_s, const ContactParams& p);

// Elastic energy stored in the contact [J]: normal k d^2.5 / 2.5 plus bristle k_t |s|^2 / 2.
double ContactElasticEnergy(const ContactKinematics& k, const ContactParams& p);

// Slip update of an anchored pair (called once per tick): returns the tangential stretch the anchor must
// keep, i.e. `stretch` shortened so that k_t |s| <= mu f_n. Zero when the pair is not in contact.
Eigen::Vector3d UpdateAnchorStretch(const Eigen::Vector3d& stretch_W, double normal_force_n,
                                    double friction, const ContactParams& p);

}  // namespace tvmpc::sim
