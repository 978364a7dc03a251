#include "common/mpc/tv_mpc_config.hpp"

#include <cmath>
#include <stdexcept>

namespace tvmpc::mpc {
namespace {

void Require(bool condition, const std::string& field, const std::string& expected) {
  if (!condition) throw std::invalid_argument("TvMpcConfig." + field + ": expected " + expected);
}

bool NonNegativeFinite(const Eigen::VectorXd& v) { return v.allFinite() && (v.array() >= 0).all(); }

}  // namespace

State MpcWeights::StateDiagonal() const {
  State d;
  d << position, velocity, angular_momentum, quaternion;
  return d;
}

const char* ToString(QpSolverKind kind) {
  switch (kind) {
    case QpSolverKind::kAuto:
      return "auto";
    case QpSolverKind::kDenseActiveSet:
      return "dense_active_set";
    case QpSolverKind::kRiccatiIpm:
      return "riccati_ipm";
  }
  return "invalid";
}

QpSolverKind ResolvedQpSolver(const TvMpcConfig& config) {
  if (config.qp_solver != QpSolverKind::kAuto) return config.qp_solver;
  return config.horizon >= kRiccatiCrossoverHorizon ? QpSolverKind::kRiccatiIpm
                                                    : QpSolverKind::kDenseActiveSet;
}

void ValidateTvMpcConfig(const TvMpcConfig& c) {
  Require(
      c.horizon >= 2 && c.horizon <= kMaxHorizon, "horizon",
      "an integer in [2, " + std::to_string(kMaxHorizon) + "], got " + std::to_string(c.horizon));
  Require(std::isfinite(c.dt_s) && c.dt_s > 0, "dt_s", "a positive step [s]");
  Require(std::isfinite(c.body.mass_kg) && c.body.mass_kg > 0, "body.mass_kg",
          "a positive mass [kg]");
  const Eigen::Matrix3d& I = c.body.inertia_body;
  Require(I.allFinite() && (I - I.transpose()).cwiseAbs().maxCoeff() < 1e-12 &&
              Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues().minCoeff() > 0,
          "body.inertia_body", "a symmetric positive definite 3x3 inertia [kg m^2]");
  Require(c.body.gravity_world.allFinite(), "body.gravity_world", "a finite vector [m/s^2]");
  Require(NonNegativeFinite(c.weights.position), "weights.position",
          "3 finite non-negative weights");
  Require(NonNegativeFinite(c.weights.velocity), "weights.velocity",
          "3 finite non-negative weights");
  Require(NonNegativeFinite(c.weights.angular_momentum), "weights.angular_momentum",
          "3 finite non-negative weights");
  Require(NonNegativeFinite(c.weights.quaternion), "weights.quaternion",
          "4 finite non-negative weights");
  Require(std::isfinite(c.weights.force) && c.weights.force > 0, "weights.force",
          "a positive force weight (it keeps the QP Hessian positive definite)");
  Require(c.reference_blend >= 0 && c.reference_blend <= 1, "reference_blend",
          "a number in [0, 1]");
  Require(std::isfinite(c.friction_mu) && c.friction_mu > 0, "friction_mu",
          "a positive friction coefficient");
  Require(std::isfinite(c.fz_max_n) && c.fz_max_n > 0, "fz_max_n", "a positive force limit [N]");
  Require(c.qp_max_iterations >= 1, "qp_max_iterations", "at least 1");
}

TvMpcConfig LoadTvMpcConfig(const config::Node& node) {
  TvMpcConfig c;
  c.horizon = node.GetOr<int>("horizon", c.horizon);
  node.Check(c.horizon >= 2 && c.horizon <= kMaxHorizon, "horizon",
             "an integer in [2, " + std::to_string(kMaxHorizon) + "]");
  c.dt_s = node.GetOr<double>("dt_s", c.dt_s);
  node.Check(c.dt_s > 0, "dt_s", "a positive step [s]");
  c.body.mass_kg = node.GetOr<double>("mass_kg", c.body.mass_kg);
  node.Check(c.body.mass_kg > 0, "mass_kg", "a positive mass [kg]");
  if (node.Has("inertia_body_kg_m2")) {
    const Eigen::VectorXd v = node.GetVector("inertia_body_kg_m2");
    if (v.size() == 3) {
      c.body.inertia_body = v.asDiagonal();
    } else if (v.size() == 9) {
      c.body.inertia_body =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.data());
    } else {
      node.Fail("inertia_body_kg_m2", "expected 3 (diagonal) or 9 (row-major) numbers");
    }
    node.Check(
        (c.body.inertia_body - c.body.inertia_body.transpose()).cwiseAbs().maxCoeff() < 1e-12 &&
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(c.body.inertia_body)
                    .eigenvalues()
                    .minCoeff() > 0,
        "inertia_body_kg_m2", "a symmetric positive definite inertia");
  }
  if (node.Has("gravity_m_s2")) c.body.gravity_world = node.GetVector("gravity_m_s2", 3);
  if (node.Has("weights")) {
    const config::Node w = node.Child("weights");
    auto read = [&w](const char* key, int size, auto* out) {
      if (!w.Has(key)) return;
      const Eigen::VectorXd v = w.GetVector(key, size);
      w.Check(v.allFinite() && (v.array() >= 0).all(), key, "finite non-negative weights");
      *out = v;
    };
    read("position", 3, &c.weights.position);
    read("velocity", 3, &c.weights.velocity);
    read("angular_momentum", 3, &c.weights.angular_momentum);
    read("quaternion", 4, &c.weights.quaternion);
    c.weights.force = w.GetOr<double>("force", c.weights.force);
    w.Check(c.weights.force > 0, "force", "a positive force weight");
  }
  c.reference_blend = node.GetOr<double>("reference_blend", c.reference_blend);
  node.Check(c.reference_blend >= 0 && c.reference_blend <= 1, "reference_blend",
             "a number in [0, 1]");
  c.friction_mu = node.GetOr<double>("friction_mu", c.friction_mu);
  node.Check(c.friction_mu > 0, "friction_mu", "a positive friction coefficient");
  c.fz_max_n = node.GetOr<double>("fz_max_n", c.fz_max_n);
  node.Check(c.fz_max_n > 0, "fz_max_n", "a positive force limit [N]");
  c.qp_max_iterations = node.GetOr<int>("qp_max_iterations", c.qp_max_iterations);
  node.Check(c.qp_max_iterations >= 1, "qp_max_iterations", "at least 1");
  if (node.Has("qp_solver")) {
    c.qp_solver = node.GetEnum<QpSolverKind>("qp_solver",
                                             {{"auto", QpSolverKind::kAuto},
                                              {"dense_active_set", QpSolverKind::kDenseActiveSet},
                                              {"riccati_ipm", QpSolverKind::kRiccatiIpm}});
  }
  node.Finish();
  try {
    ValidateTvMpcConfig(c);
  } catch (const std::invalid_argument& e) {
    node.Fail("", e.what());
  }
  return c;
}

TvMpcConfig LoadTvMpcConfigFile(const std::string& path) {
  return LoadTvMpcConfig(config::Node::LoadFile(path));
}

}  // namespace tvmpc::mpc
