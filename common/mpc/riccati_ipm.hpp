#pragma once
// A structure-exploiting solver for the TV-MPC's QP posed stage-wise (not condensed): the states
// x_1..x_N stay variables, the dynamics x_{k+1} = Ad_k x_k + Bd_k u_k + cd_k are equality
// constraints, and each stance foot's friction pyramid and normal-force limits are inequalities on
// its own force:
//
//   min  Σ_{i=1..N} ‖x_i − x*_i‖²_L + Σ_k K ‖u_k‖²
//   s.t. x_{k+1} = Ad_k x_k + Bd_k u_k + cd_k (x_0 given),  C_f f ≤ d_f for every stance foot f.
//
// It is the same QP as condensed_qp.hpp's (which eliminates the states), so both give the same
// forces. Method: a primal-dual interior point (Mehrotra predictor-corrector) whose Newton system
// is a linear-quadratic control problem, solved by a Riccati recursion over the horizon: one
// factorization per iteration costs O(N (n_x³ + n_x² n_u + n_u³)), so a solve grows linearly in N
// where the condensed Hessian (12N × 12N, dense) grows as N² to build and N³ to factor.
// docs/qp.md explains the recursion; docs/benchmarks.md has the figures.
//
// No allocation after construction and no throw in Solve(): every outcome is a qp::Status.
#include <vector>

#include <Eigen/Dense>

#include "common/mpc/horizon_model.hpp"
#include "common/qp/solver.hpp"

namespace tvmpc::mpc {

// The QP of one horizon, by reference to data the caller owns (valid during Solve()).
struct StageQp {
  const HorizonSchedule* schedule = nullptr;  // contacts, plane rotations, μ, f_z,max
  const HorizonModel* model = nullptr;        // Ad_k, reduced Bd_k, cd_k (DiscretizeHorizon)
  State x0 = State::Zero();
  const State* x_ref = nullptr;   // x*_1..x*_N at x_ref[1..N] (x_ref[0] unused)
  State weights = State::Ones();  // diagonal of L
  double force_weight = 1e-6;     // K
};

struct RiccatiIpmSettings {
  int max_iterations = 60;
  // Converged when the stationarity, dynamics and slack residuals (inf-norm) and the mean
  // complementarity s·λ are all below `tolerance`. The force weight K is small (1e-6), so the
  // forces' least-observed directions are fixed by K alone: a residual r moves them by r / 2K,
  // which is why the default is tight. When the iteration can make no more progress (a
  // factorization breaks down, the step collapses, or the iteration limit is reached) a point
  // within `acceptable_tolerance` is still reported as optimal.
  double tolerance = 1e-12;
  double acceptable_tolerance = 1e-8;
  // Complementarity s·λ of the starting point, per row, on a cold start; a warm start begins
  // closer to the central path (warm_start_mu).
  double initial_mu = 1.0;
  double warm_start_mu = 1e-3;
  double step_fraction = 0.995;  // fraction of the step to the boundary of s, λ ≥ 0
  // Polish (crossover to the active set): once the mean complementarity is below polish_mu, the
  // rows with λ > s are taken as active and the equality-constrained QP on them is solved exactly
  // by one Riccati recursion in each foot's remaining force directions. The result is kept when it
  // is a KKT point (inactive rows feasible, active multipliers ≥ 0, to polish_tolerance relative);
  // otherwise the interior point goes on (and polishes again after μ has fallen 100×). The
  // polished optimum is exact to rounding, as an active-set method's is. 0 disables polishing.
  double polish_mu = 1e-2;
  double polish_tolerance = 1e-9;
};

class RiccatiIpm {
 public:
  // Workspace for horizons up to max_horizon (≤ kMaxHorizon). Throws std::invalid_argument for a
  // bad size or settings; allocates everything here.
  explicit RiccatiIpm(int max_horizon, const RiccatiIpmSettings& settings = {});

  // Solves `qp`. result->x gets the stance forces in the condensed order (condensed_qp.hpp: step
  // by step, stance legs in leg order, 3 each), result->y the multipliers of the condensed QP's
  // rows (kRowsPerFoot per stance foot; > 0 at an upper bound, < 0 at a lower one), result->z zeros
  // (the QP has no variable bounds), result->objective the stage-wise cost above; the residuals
  // are those of the stage-wise KKT system. Result vectors are resized only if their size differs
  // from the QP's (size them once for no allocation). `initial_forces` (nullable, same layout as
  // result->x; its first n entries are read) warm-starts: feet whose guess lies strictly inside
  // their pyramid start from it, the others (or NaN guesses) from a nominal normal force.
  qp::Status Solve(const StageQp& qp, const Eigen::VectorXd* initial_forces, qp::Result* result);

  // States x_0..x_N of the last solution (x_0 = the QP's x0).
  const State& state(int k) const;
  // True when the last Solve ended with an accepted polish (an exact active-set optimum).
  bool last_polished() const { return polished_; }
  int max_horizon() const { return static_cast<int>(stages_.size()); }

  // Friction rows per stance foot in the stage-wise form: the kFrictionFaces faces, the upper
  // normal-force limit n · f ≤ f_z,max and the lower one −n · f ≤ 0.
  static constexpr int kFootRows = kRowsPerFoot + 1;

 private:
  using FootRows = Eigen::Matrix<double, kFootRows, 3>;
  using FootVec = Eigen::Matrix<double, kFootRows, 1>;
  using InputVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kInputSize, 1>;
  using InputMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kInputSize, kInputSize>;
  using GainMat = Eigen::Matrix<double, Eigen::Dynamic, kStateSize, 0, kInputSize, kStateSize>;

  // Everything of step k: its input u_k, the state after it x_{k+1} and its multiplier π_{k+1},
  // its feet's inequalities, and the Riccati data P_{k+1}, p_{k+1}, chol(Re_k), Kt_k, kt_k.
  struct Stage {
    int feet = 0;
    int nu = 0;
    std::array<FootRows, kNumLegs> C;
    std::array<FootVec, kNumLegs> d, s, lam, ds, dlam, rs, rc;
    // Polish: each foot's force f = f_p + Z v over the null space Z of its active rows.
    std::array<Eigen::Matrix3d, kNumLegs> Z;
    std::array<Eigen::Vector3d, kNumLegs> fp;
    std::array<int, kNumLegs> nz{};
    std::array<std::array<bool, kFootRows>, kNumLegs> active{};
    int nv = 0;
    BdReduced Bv;    // Bd Z
    InputVec v, ur;  // reduced input; r_v = 2K Zᵀ U_p
    State cp;        // cd + Bd U_p
    InputVec u, du, ru, rtu, kt;
    State x, dx, pi, dpi, rx, rpi, p, w;
    Matrix13 P;
    // Ad_k − I by its nonzeros (the SRBM's Ad is the identity but for a few couplings and the
    // quaternion rows: about 60 of 169 entries), so P·Ad and Adᵀ·(P Ad) cost 13·nnz each.
    int a_nnz = 0;
    std::array<unsigned char, kStateSize * kStateSize> a_row, a_col;
    std::array<double, kStateSize * kStateSize> a_val;
    InputMat Rt;
    InputMat L;  // lower Cholesky factor of Re_k = R̃_k + Bᵀ P_{k+1} B
    GainMat Kt;
  };

  bool Setup(const StageQp& qp, const Eigen::VectorXd* initial_forces);
  void ComputeResiduals(const StageQp& qp);
  bool Factor(const StageQp& qp);
  static void AdjointCongruence(const Stage& st,
                                Matrix13* out);  // Adᵀ P_{k+1} Ad over Ad's nonzeros
  enum class PolishOutcome { kAccepted, kRetry, kFailed };
  static constexpr int kPolishRounds = 4;         // active-set corrections per polish
  static constexpr int kPolishMaxChanges = 8;     // more changed rows (or 2 % of all) end a polish
  static constexpr int kPolishAttempts = 2;       // polishes per solve: at polish_mu, then
  static constexpr double kFinalPolishMu = 1e-9;  // once more near the end if the first failed
  bool Polish(const StageQp& qp);
  PolishOutcome PolishOnActiveSet(const StageQp& qp);
  // The input part of one stage's factorization and solves, at the stage's fixed size NU = 3 ×
  // stance feet (dispatched on the feet count so Eigen unrolls the small products).
  template <int NU>
  static bool FactorInputs(Stage* st, const BdReduced& B, double two_k, Matrix13* P_prev);
  template <int NU>
  static void BackwardInputs(Stage* st, const BdReduced& B);
  template <int NU>
  static void ForwardInputs(Stage* st, const BdReduced& B, const State& dx_prev);
  void SolveDirection(const StageQp& qp);
  double MaxStep() const;
  double Complementarity(double alpha) const;  // mean (s + α Δs)·(λ + α Δλ)
  void WriteResult(const StageQp& qp, int iterations, qp::Status status, qp::Result* result);

  RiccatiIpmSettings settings_;
  std::vector<Stage> stages_;
  int N_ = 0;
  int rows_ = 0;  // inequality rows in all
  double primal_ = 0, dual_ = 0, mu_ = 0;
  bool polished_ = false;
  State x0_;
};

}  // namespace tvmpc::mpc
