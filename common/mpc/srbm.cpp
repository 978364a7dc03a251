#include "common/mpc/srbm.hpp"

#include <cmath>

namespace tvmpc::mpc {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// R_h(q) = (w² − vᵀv) I + 2 v vᵀ + 2 w [v]× (equals R(q)·qᵀq).
Eigen::Matrix3d HomogeneousRotation(const Eigen::Vector4d& q) {
  const double w = q(0);
  const Eigen::Vector3d v = q.tail<3>();
  return (w * w - v.squaredNorm()) * Eigen::Matrix3d::Identity() + 2.0 * v * v.transpose() +
         2.0 * w * Skew(v);
}

}  // namespace

Eigen::Vector4d QuatToVector(const Eigen::Quaterniond& q) {
  return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

Eigen::Quaterniond VectorToQuat(const Eigen::Vector4d& v) {
  return Eigen::Quaterniond(v(0), v(1), v(2), v(3));
}

Eigen::Matrix3d RotationFromQuat(const Eigen::Vector4d& q) {
  return HomogeneousRotation(q) / q.squaredNorm();
}

Eigen::Matrix<double, 4, 3> QuaternionRateMatrix(const Eigen::Vector4d& q) {
  Eigen::Matrix<double, 4, 3> Q;
  Q.row(0) = -0.5 * q.tail<3>().transpose();
  Q.bottomRows<3>() = 0.5 * (q(0) * Eigen::Matrix3d::Identity() - Skew(q.tail<3>()));
  return Q;
}

State MakeState(const SrbmParams& params, const Eigen::Vector3d& r, const Eigen::Vector3d& v,
                const Eigen::Quaterniond& q, const Eigen::Vector3d& omega_world) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  State x;
  x.segment<3>(kPos) = r;
  x.segment<3>(kVel) = v;
  x.segment<3>(kMom) =
      R * params.inertia_body * R.transpose() * omega_world + params.mass_kg * r.cross(v);
  x.segment<4>(kQuat) = QuatToVector(q);
  return x;
}

Eigen::Vector3d AngularVelocityWorld(const SrbmParams& params, const State& x) {
  const Eigen::Vector3d h =
      x.segment<3>(kMom) - params.mass_kg * x.segment<3>(kPos).cross(x.segment<3>(kVel));
  const Eigen::Matrix3d R = RotationFromQuat(x.segment<4>(kQuat));
  return R * params.inertia_body.inverse() * (R.transpose() * h);
}

Eigen::Vector4d QuaternionRate(const SrbmParams& params, const State& x) {
  return QuaternionRateMatrix(x.segment<4>(kQuat)) * AngularVelocityWorld(params, x);
}

void QuaternionRateJacobian(const SrbmParams& params, const State& x, Eigen::Vector4d* F,
                            Matrix4x13* dF_dx) {
  const double m = params.mass_kg;
  const Eigen::Vector3d r = x.segment<3>(kPos);
  const Eigen::Vector3d rd = x.segment<3>(kVel);
  const Eigen::Vector4d q = x.segment<4>(kQuat);
  const double w = q(0);
  const Eigen::Vector3d v = q.tail<3>();
  const double s = q.squaredNorm();

  const Eigen::Vector3d h = x.segment<3>(kMom) - m * r.cross(rd);  // L, about the CoM
  const Eigen::Matrix3d Rh = HomogeneousRotation(q);
  const Eigen::Matrix3d R = Rh / s;
  const Eigen::Matrix3d D = params.inertia_body.inverse();
  const Eigen::Matrix3d Iinv = R * D * R.transpose();
  const Eigen::Vector3d omega = Iinv * h;
  const Eigen::Matrix<double, 4, 3> Q = QuaternionRateMatrix(q);
  const Eigen::Matrix<double, 4, 3> QIinv = Q * Iinv;

  *F = Q * omega;
  dF_dx->block<4, 3>(0, kPos) = m * QIinv * Skew(rd);
  dF_dx->block<4, 3>(0, kVel) = -m * QIinv * Skew(r);
  dF_dx->block<4, 3>(0, kMom) = QIinv;

  // ∂(Q(q) ω)/∂q with ω fixed: ½ [[0, −ωᵀ], [ω, [ω]×]].
  Eigen::Matrix4d dF_dq;
  dF_dq(0, 0) = 0;
  dF_dq.block<1, 3>(0, 1) = -0.5 * omega.transpose();
  dF_dq.block<3, 1>(1, 0) = 0.5 * omega;
  dF_dq.block<3, 3>(1, 1) = 0.5 * Skew(omega);

  // ∂ω/∂q_j = R'_j D Rᵀ h + R D R'_jᵀ h, with R'_j = ∂R_h/∂q_j / s − 2 q_j R_h / s².
  const Eigen::Vector3d b = D * (R.transpose() * h);
  Eigen::Matrix<double, 3, 4> domega_dq;
  for (int j = 0; j < 4; ++j) {
    Eigen::Matrix3d dRh;
    if (j == 0) {
      dRh = 2.0 * w * Eigen::Matrix3d::Identity() + 2.0 * Skew(v);
    } else {
      const int k = j - 1;
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
      dRh = -2.0 * v(k) * Eigen::Matrix3d::Identity() +
            2.0 * (e * v.transpose() + v * e.transpose()) + 2.0 * w * Skew(e);
    }
    const Eigen::Matrix3d dR = dRh / s - (2.0 * q(j) / (s * s)) * Rh;
    domega_dq.col(j) = dR * b + R * (D * (dR.transpose() * h));
  }
  dF_dq += Q * domega_dq;
  dF_dx->block<4, 4>(0, kQuat) = dF_dq;
}

State SrbmDynamics(const SrbmParams& params, const State& x, const Input& u,
                   const FootPositions& feet, const ContactFlags& contact) {
  const double m = params.mass_kg;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) continue;
    const Eigen::Vector3d f = u.segment<3>(3 * leg);
    force += f;
    moment += feet[leg].cross(f);
  }
  State xd;
  xd.segment<3>(kPos) = x.segment<3>(kVel);
  xd.segment<3>(kVel) = force / m + params.gravity_world;
  xd.segment<3>(kMom) = moment + m * x.segment<3>(kPos).cross(params.gravity_world);
  xd.segment<4>(kQuat) = QuaternionRate(params, x);
  return xd;
}

void LinearizeSrbm(const SrbmParams& params, const State& x_ref, const FootPositions& feet,
                   const ContactFlags& contact, ContinuousModel* model) {
  const double m = params.mass_kg;
  Matrix13& A = model->A;
  Matrix13x12& B = model->B;
  A.setZero();
  B.setZero();
  A.block<3, 3>(kPos, kVel).setIdentity();
  A.block<3, 3>(kMom, kPos) = -m * Skew(params.gravity_world);
  Eigen::Vector4d F;
  Matrix4x13 dF;
  QuaternionRateJacobian(params, x_ref, &F, &dF);
  A.block<4, kStateSize>(kQuat, 0) = dF;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contact[leg]) continue;
    B.block<3, 3>(kVel, 3 * leg) = Eigen::Matrix3d::Identity() / m;
    B.block<3, 3>(kMom, 3 * leg) = Skew(feet[leg]);
  }
  // c = f(x*, 0) − A x*: zero in the r and L2 rows (exactly linear), g in the ṙ rows, F − ∂F/∂x x*
  // for q.
  model->c.setZero();
  model->c.segment<3>(kVel) = params.gravity_world;
  model->c.segment<4>(kQuat) = F - dF * x_ref;
}

void DiscretizeZoh(const ContinuousModel& model, double dt_s, DiscreteModel* discrete) {
  constexpr int kTerms = 10;
  const double norm = (model.A * dt_s).cwiseAbs().rowwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const double h = std::ldexp(dt_s, -squarings);
  const Matrix13 M = model.A * h;
  // T = Σ_k M^k/(k+1)! by Horner; then Ψ(h) = h T and Φ(h) = I + M T.
  Matrix13 T = Matrix13::Identity();
  for (int k = kTerms; k >= 1; --k) {
    T = Matrix13::Identity() + (M * T) / static_cast<double>(k + 1);
  }
  Matrix13 Phi = Matrix13::Identity() + M * T;
  Matrix13 Psi = h * T;
  for (int i = 0; i < squarings; ++i) {
    Psi = Psi + Phi * Psi;
    Phi = Phi * Phi;
  }
  discrete->Ad = Phi;
  discrete->Bd = Psi * model.B;
  discrete->cd = Psi * model.c;
}

void DiscretizeSrbmZoh(const ContinuousModel& model, double dt_s, DiscreteModel* discrete) {
  constexpr int kTerms = 14;
  const Eigen::Matrix4d Fq = model.A.block<4, 4>(kQuat, kQuat);
  if ((Fq * dt_s).cwiseAbs().rowwise().sum().maxCoeff() > 0.5) {
    DiscretizeZoh(model, dt_s, discrete);
    return;
  }
  const Eigen::Matrix<double, 4, 9> E = model.A.block<4, 9>(kQuat, 0);
  const Eigen::Matrix3d G = model.A.block<3, 3>(kMom, kPos);
  const double t = dt_s;
  Matrix13& Phi = discrete->Ad;
  Matrix13 Psi;
  // (p, v, L) rows: e^{Zt} = I + Z t + Z² t²/2, ∫ = I t + Z t²/2 + Z² t³/6, with Z² having G in the
  // (L, v) block.
  Phi.setZero();
  Psi.setZero();
  Phi.topLeftCorner<9, 9>().setIdentity();
  Psi.topLeftCorner<9, 9>().diagonal().setConstant(t);
  Phi.block<3, 3>(kPos, kVel).diagonal().setConstant(t);
  Psi.block<3, 3>(kPos, kVel).diagonal().setConstant(t * t / 2);
  Phi.block<3, 3>(kMom, kPos) = G * t;
  Psi.block<3, 3>(kMom, kPos) = G * (t * t / 2);
  Phi.block<3, 3>(kMom, kVel) = G * (t * t / 2);
  Psi.block<3, 3>(kMom, kVel) = G * (t * t * t / 6);
  // Quaternion rows: R_k = [X_k, F_q^k] (q rows of A^k); Φ_q = Σ R_k t^k/k!, Ψ_q = Σ R_k
  // t^{k+1}/(k+1)!.
  Eigen::Matrix<double, 4, 9> X = Eigen::Matrix<double, 4, 9>::Zero();
  Eigen::Matrix4d Fk = Eigen::Matrix4d::Identity();  // F_q^k
  Eigen::Matrix<double, 4, 9> phi_x = Eigen::Matrix<double, 4, 9>::Zero();
  Eigen::Matrix<double, 4, 9> psi_x = Eigen::Matrix<double, 4, 9>::Zero();
  Eigen::Matrix4d phi_q = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d psi_q = t * Eigen::Matrix4d::Identity();
  double coeff = 1.0;  // t^k / k!
  for (int k = 1; k <= kTerms; ++k) {
    // X_k = X_{k−1} Z + F_q^{k−1} E, where X Z = [X_L G, X_p, 0] in (p, v, L) columns.
    Eigen::Matrix<double, 4, 9> Xn;
    Xn.leftCols<3>().noalias() = X.rightCols<3>() * G;
    Xn.middleCols<3>(3) = X.leftCols<3>();
    Xn.rightCols<3>().setZero();
    Xn.noalias() += Fk * E;
    X = Xn;
    const Eigen::Matrix4d Fn = Fk * Fq;
    Fk = Fn;
    coeff *= t / k;
    const double coeff_int = coeff * t / (k + 1);
    phi_x += coeff * X;
    psi_x += coeff_int * X;
    phi_q += coeff * Fk;
    psi_q += coeff_int * Fk;
  }
  Phi.block<4, 9>(kQuat, 0) = phi_x;
  Phi.block<4, 4>(kQuat, kQuat) = phi_q;
  Psi.block<4, 9>(kQuat, 0) = psi_x;
  Psi.block<4, 4>(kQuat, kQuat) = psi_q;
  // B has rows only in v and L; c only in v and q.
  discrete->Bd.noalias() = Psi.middleCols<6>(kVel) * model.B.middleRows<6>(kVel);
  discrete->cd.noalias() = Psi.middleCols<3>(kVel) * model.c.segment<3>(kVel);
  discrete->cd.noalias() += Psi.middleCols<4>(kQuat) * model.c.segment<4>(kQuat);
}

}  // namespace tvmpc::mpc
