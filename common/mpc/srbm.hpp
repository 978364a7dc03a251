#pragma once
// Single-rigid-body model (SRBM) of the paper, eq. (11), its analytic linearization (12–13, 20–22)
// and its exact zero-order-hold discretization (23). Pure functions over a const SrbmParams; no
// allocation, no throw.
//
// Conventions (see docs/mpc.md):
//   x = [r (3), ṙ (3), L2 (3), q (4)]: CoM position and velocity in the world frame [m, m/s]; L2 =
//   L + m r × ṙ the angular momentum about the WORLD origin [N·m·s]; q = (w, x, y, z) the
//   body→world rotation. u = [f_FR, f_FL, f_HR, f_HL]: world-frame ground reaction forces [N]; r_p
//   the world foot positions [m]. ω = I(q)⁻¹ L is the WORLD-frame angular velocity, I(q) = R(q) I_B
//   R(q)ᵀ, and q̇ = ½ [0, ω] ⊗ q (left product, Hamilton convention) = Q(q) ω with Q(q) = ½ [−vᵀ; w
//   I₃ − [v]×] for q = (w, v). R(q) = R_h(q) / (qᵀq) with R_h the homogeneous quadratic form, so
//   I(q)⁻¹ is defined (and differentiated) for non-unit q as the rotation of q/|q|; F is then well
//   defined off the unit sphere, which the linearization needs.
#include <array>

#include <Eigen/Dense>

#include "common/mpc/planner_interface.hpp"

namespace tvmpc::mpc {

// Lumped body of the MPC (not the multibody robot): MIT's values by default.
struct SrbmParams {
  double mass_kg = 9.0;
  Eigen::Matrix3d inertia_body =
      Eigen::Vector3d(0.07, 0.26, 0.242).asDiagonal();           // I_B about the CoM [kg·m²]
  Eigen::Vector3d gravity_world = Eigen::Vector3d(0, 0, -9.81);  // g [m/s²]
};

// State block offsets in x.
inline constexpr int kPos = 0;
inline constexpr int kVel = 3;
inline constexpr int kMom = 6;
inline constexpr int kQuat = 9;

using Matrix13 = Eigen::Matrix<double, kStateSize, kStateSize>;
using Matrix13x12 = Eigen::Matrix<double, kStateSize, kInputSize>;
using Matrix4x13 = Eigen::Matrix<double, 4, kStateSize>;
using FootPositions = std::array<Eigen::Vector3d, kNumLegs>;
using ContactFlags = std::array<bool, kNumLegs>;

// Quaternion stored in x (w, x, y, z) ↔ Eigen.
Eigen::Vector4d QuatToVector(const Eigen::Quaterniond& q);
Eigen::Quaterniond VectorToQuat(const Eigen::Vector4d& v);

// Pack a measured body state into x (L2 = R I_B Rᵀ ω + m r × ṙ).
State MakeState(const SrbmParams& params, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_world);
// World-frame angular velocity ω = I(q)⁻¹ (L2 − m r × ṙ) of a state.
Eigen::Vector3d AngularVelocityWorld(const SrbmParams& params, const State& x);

// Q(q) (4×3): q̇ = Q(q) ω for world-frame ω.
Eigen::Matrix<double, 4, 3> QuaternionRateMatrix(const Eigen::Vector4d& q);
// R(q) = R_h(q)/(qᵀq), body → world.
Eigen::Matrix3d RotationFromQuat(const Eigen::Vector4d& q);

// F(x) = Q(q) I(q)⁻¹ (L2 − m r × ṙ), the quaternion rate (eq. 11, third row).
Eigen::Vector4d QuaternionRate(const SrbmParams& params, const State& x);
// F(x) and its analytic Jacobian ∂F/∂x = [∂F/∂r, ∂F/∂ṙ, ∂F/∂L2, ∂F/∂q] (4×13), including ∂I(q)⁻¹/∂q
// through R(q).
void QuaternionRateJacobian(const SrbmParams& params, const State& x, Eigen::Vector4d* F,
                            Matrix4x13* dF_dx);

// Nonlinear dynamics ẋ = f(x, u) of eq. (11) (with the 1/m the paper's text drops). Forces of legs
// not in contact are ignored (treated as zero).
State SrbmDynamics(const SrbmParams& params, const State& x, const Input& u,
                   const FootPositions& feet, const ContactFlags& contact);

// Continuous affine model ẋ ≈ A x + B u + c around the reference x* (eq. 20–22). Because f is
// affine in u (B does not depend on x), c = f(x*, u*) − A x* − B u* is the same for every u*; we
// use u* = 0: c = f(x*, 0) − A x*, which makes the model exact at x = x* for any u. Columns of B
// for legs not in contact are zero.
struct ContinuousModel {
  Matrix13 A;
  Matrix13x12 B;
  State c;
};
void LinearizeSrbm(const SrbmParams& params, const State& x_ref, const FootPositions& feet,
                   const ContactFlags& contact, ContinuousModel* model);

// Discrete model x[n+1] = Ad x[n] + Bd u[n] + cd (eq. 23) for an input held constant over dt
// (zero-order hold).
struct DiscreteModel {
  Matrix13 Ad;
  Matrix13x12 Bd;
  State cd;
};
// Exact ZOH: exp([[A, B, c],[0, 0, 0]] dt) = [[Φ, Ψ B, Ψ c],[0, I, ...]] with Φ = e^{A dt}, Ψ =
// ∫₀^dt e^{A s} ds. Φ and Ψ come from a Taylor series of A dt/2^s (‖·‖∞ ≤ 0.5, 10 terms, truncation
// < 1e-11 relative) followed by s squarings Φ(2h) = Φ(h)², Ψ(2h) = (I + Φ(h)) Ψ(h). Only the 13×13
// blocks are formed, not the 26×26 matrix.
void DiscretizeZoh(const ContinuousModel& model, double dt_s, DiscreteModel* discrete);

// The same exact ZOH for a model with the SRBM's structure (as built by LinearizeSrbm: ṗ = v, v̇ =
// 0, L̇ = G p, q̇ = E (p, v, L) + F_q q), about 10× cheaper: the (p, v, L) block is nilpotent (Z³ =
// 0) so its exponential is a closed-form polynomial, and only the 4 quaternion rows are summed as a
// series, X_k = X_{k−1} Z + F_q^{k−1} E. Falls back to DiscretizeZoh when ‖F_q dt‖∞ > 0.5 (spins
// faster than ~20 rad/s at dt = 0.026 s).
void DiscretizeSrbmZoh(const ContinuousModel& model, double dt_s, DiscreteModel* discrete);

}  // namespace tvmpc::mpc
