#pragma once
// Settings of the time-varying MPC (docs/mpc.md lists every key with its default). Built once at
// setup by LoadTvMpcConfig (throws config::ConfigError naming file and key) or by hand and checked
// by ValidateTvMpcConfig (throws std::invalid_argument naming the field).
#include <string>

#include <Eigen/Dense>

#include "common/config/yaml_config.hpp"
#include "common/mpc/planner_interface.hpp"
#include "common/mpc/srbm.hpp"

namespace tvmpc::mpc {

// Diagonal weights of the cost ‖X − X*‖²_L + ‖U‖²_K (eq. 25), the same at every step 1..N. Defaults
// were tuned in the offline closed-loop tests (common/mpc/tests/closed_loop_test.cpp): with the
// paper's rule (reference = previous prediction) the command and the targets enter only through the
// tail, so position weights must be high and the force weight low, or the body sags and drifts
// (force 1e-5 sagged 3 cm in a 3 s trot). A quaternion component is about half an angle: weight 200
// on q ≈ 50 per rad² on the angle. L2_z = 20 damps the yaw-rate ripple at high turn rates (0.09 →
// 0.007 rad/s at 4 rad/s); L2_x,y stay low, they carry m r × ṙ about the world origin.
struct MpcWeights {
  Eigen::Vector3d position = Eigen::Vector3d(300, 300, 300);         // r [1/m²]
  Eigen::Vector3d velocity = Eigen::Vector3d(1, 1, 1);               // ṙ [s²/m²]
  Eigen::Vector3d angular_momentum = Eigen::Vector3d(1, 1, 20);      // L2 [1/(N·m·s)²]
  Eigen::Vector4d quaternion = Eigen::Vector4d(200, 200, 200, 200);  // q (w, x, y, z)
  double force = 1e-6;  // K, every force component [1/N²]
  State StateDiagonal() const;
};

// The QP solver of the TV-MPC. Both solve the same QP to the same optimum (tested to 1e-6):
//   dense_active_set — condense (eliminate the states, condensed_qp.hpp) and solve the dense
//                      12N-variable QP by the active-set method (common/qp); cost grows as N²–N³.
//   riccati_ipm      — keep the stage structure and solve by an interior point whose Newton steps
//                      are Riccati recursions (riccati_ipm.hpp); cost grows as N.
//   auto             — riccati_ipm from kRiccatiCrossoverHorizon steps on, dense_active_set below
//                      (the crossover measured by mpc_bench, docs/benchmarks.md).
enum class QpSolverKind { kAuto, kDenseActiveSet, kRiccatiIpm };
inline constexpr int kRiccatiCrossoverHorizon = 5;
const char* ToString(QpSolverKind kind);

struct TvMpcConfig {
  int horizon = 10;  // N steps, 2..kMaxHorizon
  double dt_s =
      0.026;  // MPC step; Update() is expected once per dt_s (the shift of eq. 19 is one step)
  SrbmParams body;  // lumped mass/inertia of the MPC model
  MpcWeights weights;
  // Tracking reference = (1 − blend)·(linearization point, the paper's rule) + blend·(heuristic);
  // in [0, 1].
  double reference_blend = 0.0;
  double friction_mu =
      0.4;  // default μ for schedules built from this config (the schedule carries μ per foot)
  double fz_max_n = 120.0;      // default normal-force limit per foot [N]
  int qp_max_iterations = 500;  // the dense active set's iteration limit
  QpSolverKind qp_solver = QpSolverKind::kAuto;
};

// The solver `config` runs: its qp_solver, with auto resolved by the horizon.
QpSolverKind ResolvedQpSolver(const TvMpcConfig& config);

// Throws std::invalid_argument naming the field (horizon < 2 or > kMaxHorizon, dt ≤ 0, mass ≤ 0,
// inertia not symmetric positive definite, negative or non-finite weights, force weight ≤ 0, blend
// outside [0,1], μ ≤ 0, fz_max ≤ 0, iterations < 1).
void ValidateTvMpcConfig(const TvMpcConfig& config);

// Reads the keys of a `tv_mpc` mapping (every key optional, defaults above; unknown keys are an
// error):
//   horizon, dt_s, mass_kg, inertia_body_kg_m2 (3 = diagonal, or 9 row-major), gravity_m_s2 (3),
//   weights: {position (3), velocity (3), angular_momentum (3), quaternion (4), force},
//   reference_blend, friction_mu, fz_max_n, qp_max_iterations, qp_solver (auto |
//   dense_active_set | riccati_ipm).
// Calls node.Finish() and ValidateTvMpcConfig; config errors come back as config::ConfigError
// naming the key.
TvMpcConfig LoadTvMpcConfig(const config::Node& node);
TvMpcConfig LoadTvMpcConfigFile(const std::string& path);

}  // namespace tvmpc::mpc
