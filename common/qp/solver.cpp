// Goldfarb–Idnani dual active-set method for dense convex QPs (docs/qp.md).
//
// Internal form, after fixed variables (lb = ub) are eliminated: nr free variables, every
// constraint side written as nᵀx ≥ b. With H = LLᵀ and N the normals of the q active sides,
// the solver keeps the thin QR factorisation L⁻¹N = Q1 R (Q1: nr×q orthonormal, R: q×q upper
// triangular). GI's J = L⁻ᵀ[Q1 Q2] is never formed: J2 J2ᵀ n = L⁻ᵀ(I − Q1Q1ᵀ)L⁻¹n, so adding a
// constraint costs two triangular solves plus O(nr·q), and dropping one costs q Givens
// rotations on R and Q1. Multipliers u ≥ 0 satisfy Hx + g = N u for the active sides.
#include "common/qp/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/qp/kkt.hpp"

namespace tvmpc::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// ‖(I − Q1Q1ᵀ)L⁻¹n‖ / ‖L⁻¹n‖ below this: the normal is a combination of the active normals.
constexpr double kDependence = 1e-10;
// Dual step components r_j at or below this (relative to max |r|) do not block a step.
constexpr double kBlockingRatio = 1e-13;
// Cholesky pivot² below this fraction of max diag(H): H is treated as semidefinite.
constexpr double kSingularPivot = 1e-12;
// Proximal weight (relative to max diag(H)) of the outer iterations for semidefinite H.
constexpr double kProximalWeight = 1e-6;
constexpr int kMaxProximalIterations = 400;
// Second Gram–Schmidt pass when ‖w‖² < this · ‖v‖² ("twice is enough" with η² = 1/2).
constexpr double kReorthogonalize = 0.5;

// Encoding of a constraint side in the active set and in the warm start vectors.
constexpr int kLower = -1;
constexpr int kUpper = 1;
constexpr int kEquality = 2;

// What a row of A is, once the problem is reduced.
enum class RowKind : int {
  kInequality,          // at least one finite side, lbA < ubA
  kEquality,            // lbA = ubA, in the active set
  kRedundantEquality,   // lbA = ubA but dependent on earlier equalities; checked for consistency
  kIgnored,             // no finite side, or no free variable (consistency checked up front)
};

bool HasBound(double b) { return std::abs(b) < kInfinity; }

bool AnyNaN(const Eigen::VectorXd& v) { return v.hasNaN(); }

// Branch-free finiteness test: x·0 is 0 for finite x and NaN for ±inf or NaN.
// Takes any dense expression by reference: a VectorXd bound to `const MatrixXd&` would be copied
// into a temporary matrix (one heap allocation per Solve).
template <class Derived>
bool AllFinite(const Eigen::DenseBase<Derived>& m) {
  return m.size() == 0 || std::isfinite((m.derived().array() * 0.0).sum());
}

}  // namespace

const char* ToString(Status status) {
  switch (status) {
    case Status::kOptimal: return "optimal";
    case Status::kInfeasible: return "infeasible";
    case Status::kUnbounded: return "unbounded";
    case Status::kMaxIterations: return "max_iterations";
    case Status::kNumericalFailure: return "numerical_failure";
    case Status::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

struct Solver::Impl {
  Impl(int max_n_in, int max_m_in, const Settings& settings_in);

  Status Solve(const Problem& problem, const WarmStart* warm, Result* result);

  // --- setup of one solve ---
  // Sizes, bounds, finiteness of H and g, symmetry of H, warm-start vectors.
  bool Validate(const Problem& problem, const WarmStart* warm) const;
  // Eliminates fixed variables and builds the sparse rows; kInvalidInput for non-finite A,
  // kInfeasible for a row without free variables outside its bounds, else kOptimal.
  Status Reduce(const Problem& problem);
  bool Factorize(const Problem& problem, double shift);

  // --- normals of constraint sides: code < nr is a bound of free variable `code`, otherwise
  // row code − nr; side is kLower/kUpper/kEquality ---
  double Sigma(int side) const { return side == kUpper ? -1.0 : 1.0; }
  double Rhs(int code, int side) const;
  double NormalDot(int code, int side, const double* vec) const;
  // v = L⁻¹ n for the side (zero above v_start); returns ‖v‖².
  double SolveNormal(int code, int side);

  // --- active-set factorisation ---
  // Computes d1 = Q1ᵀv and w = (I − Q1Q1ᵀ)v (reorthogonalised); returns ‖w‖².
  double Project();
  void Append(int code, int side, double multiplier, double w_norm2);
  void Drop(int k);
  // Adds a side to the factorisation without moving x; false if dependent on the active set.
  bool AddToFactorization(int code, int side);
  // Minimiser of ½xᵀHx + gᵀx subject to the active sides as equalities Nᵀx = b, from the
  // factorisations: x = L⁻ᵀ(Q1(R⁻ᵀb + Q1ᵀL⁻¹g) − L⁻¹g), u = R⁻¹(R⁻ᵀb + Q1ᵀL⁻¹g). Takes L⁻¹g;
  // `rhs` (b) is overwritten.
  void SolveEqualityKkt(const Eigen::VectorXd& transformed_gradient, Eigen::VectorXd* rhs,
                        Eigen::VectorXd* x_out, Eigen::VectorXd* u_out);
  // x and u on the current active set with the current g (gt must be L⁻¹g).
  void SolveOnActiveSet();
  // One step of iterative refinement of x, u on the final active set (residuals from the
  // original H; matters for ill-conditioned H).
  void Refine(const Problem& problem);
  void ComputeGradientTransform();  // gt = L⁻¹ g
  // Drops active inequality sides with negative multipliers (recomputing x, u) until none is.
  bool DropNegativeMultipliers(int* iterations);
  void SetState(int code, int side);

  // --- main loop ---
  Status RunDual(int* iterations);
  Status RunProximal(const Problem& problem, int* iterations);
  bool IsUnboundedDirection(const Problem& problem, const double* d) const;

  void WriteResult(const Problem& problem, Status status, int iterations, Result* result);

  int max_n, max_m;
  Settings settings;

  // Reduced problem.
  int n = 0, m = 0, nr = 0;
  Eigen::VectorXi free_index;   // reduced → full variable index
  Eigen::VectorXi reduced_of;   // full → reduced, −1 if fixed
  Eigen::MatrixXd L;            // H_ff, then its Cholesky factor (lower)
  Eigen::VectorXd g0;           // reduced gradient g_f + H_f,fixed x_fixed
  Eigen::VectorXd g;            // gradient in use (g0, or g0 − ρ x_k in proximal mode)
  Eigen::VectorXd lb, ub;       // bounds of free variables
  Eigen::VectorXi row_start;    // sparse rows over free variables: entries [start_i, start_i+1)
  Eigen::VectorXi row_col;
  Eigen::VectorXd row_val;
  Eigen::VectorXd row_lb, row_ub, row_inv_norm;
  Eigen::VectorXi row_kind;
  bool semidefinite = false;
  double rho = 0.0;

  // Active set.
  int q = 0;
  Eigen::VectorXi act_code, act_side;
  Eigen::MatrixXd Q1, R;
  Eigen::VectorXd u;
  Eigen::VectorXi bound_state, row_state;  // current side of each bound/row (0 = inactive)

  // Scratch.
  Eigen::VectorXd x, v, w, z, d1, r, gt, bq, cq, x_prev, delta_prev, full_x, full_hx, rd, dx, du;
  Eigen::VectorXd kkt_scratch;  // max_n + max_m
  int v_start = 0;

  WarmStart active_set;  // filled by Solver::active_set() from bound_state/row_state
  Eigen::VectorXi last_bound_state, last_row_state;
  int last_n = 0, last_m = 0;
};

Solver::Impl::Impl(int max_n_in, int max_m_in, const Settings& settings_in)
    : max_n(max_n_in), max_m(max_m_in), settings(settings_in) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("qp::Solver: " + what);
  };
  require(max_n >= 0 && max_m >= 0, "max_n and max_m must be >= 0, got " +
                                        std::to_string(max_n) + ", " + std::to_string(max_m));
  require(settings.max_iterations > 0, "Settings.max_iterations must be > 0");
  require(std::isfinite(settings.primal_tolerance) && settings.primal_tolerance > 0.0,
          "Settings.primal_tolerance must be finite and > 0");
  require(std::isfinite(settings.dual_tolerance) && settings.dual_tolerance > 0.0,
          "Settings.dual_tolerance must be finite and > 0");
  free_index.resize(max_n);
  reduced_of.resize(max_n);
  L.resize(max_n, max_n);
  g0.resize(max_n);
  g.resize(max_n);
  lb.resize(max_n);
  ub.resize(max_n);
  row_start.resize(max_m + 1);
  row_col.resize(static_cast<Eigen::Index>(max_m) * max_n);
  row_val.resize(static_cast<Eigen::Index>(max_m) * max_n);
  row_lb.resize(max_m);
  row_ub.resize(max_m);
  row_inv_norm.resize(max_m);
  row_kind.resize(max_m);
  act_code.resize(max_n);
  act_side.resize(max_n);
  Q1.resize(max_n, max_n);
  R.resize(max_n, max_n);
  u.resize(max_n);
  bound_state.resize(max_n);
  row_state.resize(max_m);
  for (Eigen::VectorXd* vec : {&x, &v, &w, &z, &d1, &r, &gt, &bq, &cq, &x_prev, &delta_prev,
                               &full_x, &full_hx, &rd, &dx, &du}) {
    vec->setZero(max_n);
  }
  kkt_scratch.setZero(max_n + max_m);
  last_bound_state.setZero(max_n);
  last_row_state.setZero(max_m);
}

bool Solver::Impl::Validate(const Problem& p, const WarmStart* warm) const {
  const Eigen::Index pn = p.g.size();
  const Eigen::Index pm = p.A.rows();
  if (pn > max_n || pm > max_m) return false;
  if (p.H.rows() != pn || p.H.cols() != pn) return false;
  if (p.A.cols() != pn && !(pm == 0)) return false;
  if (p.lbA.size() != pm || p.ubA.size() != pm || p.lb.size() != pn || p.ub.size() != pn) {
    return false;
  }
  if (!AllFinite(p.g)) return false;  // A is checked while Reduce() reads it
  if (AnyNaN(p.lb) || AnyNaN(p.ub) || AnyNaN(p.lbA) || AnyNaN(p.ubA)) return false;
  for (Eigen::Index j = 0; j < pn; ++j) {
    if (p.lb(j) > p.ub(j) || p.lb(j) >= kInfinity || p.ub(j) <= -kInfinity) return false;
  }
  for (Eigen::Index i = 0; i < pm; ++i) {
    if (p.lbA(i) > p.ubA(i) || p.lbA(i) >= kInfinity || p.ubA(i) <= -kInfinity) return false;
  }
  // H finite and symmetric (relative to its largest entry), in one pass over the lower triangle.
  double zero_or_nan = 0.0, max_abs = 0.0, max_asym = 0.0;
  for (Eigen::Index j = 0; j < pn; ++j) {
    for (Eigen::Index i = j; i < pn; ++i) {
      const double lower = p.H(i, j);
      const double upper = p.H(j, i);
      zero_or_nan += lower * 0.0 + upper * 0.0;
      max_abs = std::max(max_abs, std::abs(lower));
      max_asym = std::max(max_asym, std::abs(lower - upper));
    }
  }
  if (!std::isfinite(zero_or_nan) || max_asym > 1e-9 * std::max(1.0, max_abs)) return false;
  // A warm start of other sizes (e.g. empty, or from before the problem changed size) is
  // ignored by Solve(); entries outside {−1, 0, 1, 2} are a caller bug.
  if (warm != nullptr) {
    if (warm->bounds_active.size() == pn && warm->rows_active.size() == pm) {
      for (Eigen::Index j = 0; j < pn; ++j) {
        const int s = warm->bounds_active(j);
        if (s < -1 || s > 2) return false;
      }
      for (Eigen::Index i = 0; i < pm; ++i) {
        const int s = warm->rows_active(i);
        if (s < -1 || s > 2) return false;
      }
    }
  }
  return true;
}

Status Solver::Impl::Reduce(const Problem& p) {
  n = p.num_variables();
  m = p.num_constraints();
  nr = 0;
  for (int j = 0; j < n; ++j) {
    if (p.lb(j) == p.ub(j)) {
      reduced_of(j) = -1;
    } else {
      reduced_of(j) = nr;
      free_index(nr) = j;
      lb(nr) = p.lb(j);
      ub(nr) = p.ub(j);
      ++nr;
    }
  }
  // Reduced gradient: g_f + H_f,fixed · x_fixed.
  for (int a = 0; a < nr; ++a) g0(a) = p.g(free_index(a));
  if (nr < n) {
    for (int j = 0; j < n; ++j) {
      if (reduced_of(j) >= 0 || p.lb(j) == 0.0) continue;
      const double xj = p.lb(j);
      for (int a = 0; a < nr; ++a) g0(a) += p.H(free_index(a), j) * xj;
    }
  }
  // Sparse rows over the free variables, scanning A column by column (column-major storage).
  for (int i = 0; i < m; ++i) row_start(i) = i * nr;  // provisional per-row slots of capacity nr
  Eigen::VectorXi& count = row_state;                 // reused as per-row counters here
  for (int i = 0; i < m; ++i) count(i) = 0;
  for (int i = 0; i < m; ++i) {
    row_lb(i) = p.lbA(i);
    row_ub(i) = p.ubA(i);
  }
  double zero_or_nan = 0.0;  // finiteness of A: x·0 is NaN for ±inf and NaN
  for (int j = 0; j < n; ++j) {
    const int a = reduced_of(j);
    const double* col = p.A.data() + static_cast<Eigen::Index>(j) * m;
    for (int i = 0; i < m; ++i) zero_or_nan += col[i] * 0.0;
    if (a < 0) {
      const double xj = p.lb(j);
      if (xj == 0.0) continue;
      for (int i = 0; i < m; ++i) {
        if (col[i] != 0.0) {
          if (HasBound(row_lb(i))) row_lb(i) -= col[i] * xj;
          if (HasBound(row_ub(i))) row_ub(i) -= col[i] * xj;
        }
      }
      continue;
    }
    auto emit = [&](int i) {
      if (col[i] != 0.0) {
        const int slot = i * nr + count(i)++;
        row_col(slot) = a;
        row_val(slot) = col[i];
      }
    };
    // A is mostly zeros in MPC problems: skip all-zero chunks of 8 with one branch.
    int i = 0;
    for (; i + 8 <= m; i += 8) {
      const bool any = (col[i] != 0.0) | (col[i + 1] != 0.0) | (col[i + 2] != 0.0) |
                       (col[i + 3] != 0.0) | (col[i + 4] != 0.0) | (col[i + 5] != 0.0) |
                       (col[i + 6] != 0.0) | (col[i + 7] != 0.0);
      if (!any) continue;
      for (int k = i; k < i + 8; ++k) emit(k);
    }
    for (; i < m; ++i) emit(i);
  }
  if (!std::isfinite(zero_or_nan)) return Status::kInvalidInput;
  // Compact the slots into consecutive storage.
  int offset = 0;
  for (int i = 0; i < m; ++i) {
    const int src = i * nr;
    const int len = count(i);
    for (int k = 0; k < len; ++k) {
      row_col(offset + k) = row_col(src + k);
      row_val(offset + k) = row_val(src + k);
    }
    row_start(i) = offset;
    offset += len;
  }
  row_start(m) = offset;
  for (int i = 0; i < m; ++i) {
    const bool has_l = HasBound(row_lb(i));
    const bool has_u = HasBound(row_ub(i));
    const int len = row_start(i + 1) - row_start(i);
    double norm2 = 0.0;
    for (int k = row_start(i); k < row_start(i + 1); ++k) norm2 += row_val(k) * row_val(k);
    row_inv_norm(i) = norm2 > 0.0 ? 1.0 / std::sqrt(norm2) : 0.0;
    if (len == 0 || (!has_l && !has_u)) {
      // A row without free variables is a constant 0 that must lie within its (shifted) bounds.
      const double tol = settings.primal_tolerance;
      if (len == 0 && ((has_l && row_lb(i) > tol) || (has_u && row_ub(i) < -tol))) {
        return Status::kInfeasible;
      }
      row_kind(i) = static_cast<int>(RowKind::kIgnored);
    } else if (p.lbA(i) == p.ubA(i)) {
      row_kind(i) = static_cast<int>(RowKind::kEquality);
    } else {
      row_kind(i) = static_cast<int>(RowKind::kInequality);
    }
  }
  for (int i = 0; i < m; ++i) row_state(i) = 0;
  for (int a = 0; a < nr; ++a) bound_state(a) = 0;
  return Status::kOptimal;
}

bool Solver::Impl::Factorize(const Problem& p, double shift) {
  for (int b = 0; b < nr; ++b) {
    const int jb = free_index(b);
    for (int a = b; a < nr; ++a) L(a, b) = p.H(free_index(a), jb);
    L(b, b) += shift;
  }
  if (nr == 0) return true;
  double max_diag = 0.0;
  for (int a = 0; a < nr; ++a) max_diag = std::max(max_diag, L(a, a));
  auto block = L.topLeftCorner(nr, nr);
  if (Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(block) >= 0) return false;
  for (int a = 0; a < nr; ++a) {
    if (!(L(a, a) * L(a, a) > kSingularPivot * max_diag)) return false;
  }
  return true;
}

double Solver::Impl::Rhs(int code, int side) const {
  if (code < nr) return side == kUpper ? -ub(code) : lb(code);
  const int i = code - nr;
  return side == kUpper ? -row_ub(i) : row_lb(i);
}

double Solver::Impl::NormalDot(int code, int side, const double* vec) const {
  const double sigma = Sigma(side);
  if (code < nr) return sigma * vec[code];
  const int i = code - nr;
  double sum = 0.0;
  for (int k = row_start(i); k < row_start(i + 1); ++k) sum += row_val(k) * vec[row_col(k)];
  return sigma * sum;
}

double Solver::Impl::SolveNormal(int code, int side) {
  const double sigma = Sigma(side);
  int start;
  if (code < nr) {
    start = code;
    v.segment(start, nr - start).setZero();
    v(code) = sigma;
  } else {
    const int i = code - nr;
    start = row_col(row_start(i));  // columns are stored in increasing order
    v.segment(start, nr - start).setZero();
    for (int k = row_start(i); k < row_start(i + 1); ++k) v(row_col(k)) = sigma * row_val(k);
  }
  v.head(start).setZero();
  auto seg = v.segment(start, nr - start);
  L.block(start, start, nr - start, nr - start).triangularView<Eigen::Lower>().solveInPlace(seg);
  v_start = start;
  return seg.squaredNorm();
}

double Solver::Impl::Project() {
  auto vv = v.head(nr);
  auto ww = w.head(nr);
  ww = vv;
  if (q == 0) return ww.squaredNorm();
  auto Q = Q1.topLeftCorner(nr, q);
  auto dd = d1.head(q);
  // v is zero above v_start (the first nonzero of the normal): skip those rows of Q1.
  const int tail = nr - v_start;
  dd.noalias() = Q.bottomRows(tail).transpose() * vv.tail(tail);
  ww.noalias() -= Q * dd;
  const double v2 = vv.squaredNorm();
  double w2 = ww.squaredNorm();
  // Second Gram–Schmidt pass when cancellation was significant ("twice is enough").
  if (w2 < kReorthogonalize * v2) {
    auto cc = cq.head(q);
    cc.noalias() = Q.transpose() * ww;
    ww.noalias() -= Q * cc;
    dd += cc;
    w2 = ww.squaredNorm();
  }
  return w2;
}

void Solver::Impl::SetState(int code, int side) {
  if (code < nr) {
    bound_state(code) = side;
  } else {
    row_state(code - nr) = side;
  }
}

void Solver::Impl::Append(int code, int side, double multiplier, double w_norm2) {
  const double wn = std::sqrt(w_norm2);
  for (int k = 0; k < q; ++k) R(k, q) = d1(k);
  R(q, q) = wn;
  Q1.col(q).head(nr) = w.head(nr) / wn;
  act_code(q) = code;
  act_side(q) = side;
  u(q) = multiplier;
  SetState(code, side);
  ++q;
}

void Solver::Impl::Drop(int k) {
  SetState(act_code(k), 0);
  // Remove column k of R; the trailing columns become upper Hessenberg.
  for (int c = k; c + 1 < q; ++c) {
    for (int rr = 0; rr <= c + 1; ++rr) R(rr, c) = R(rr, c + 1);
    act_code(c) = act_code(c + 1);
    act_side(c) = act_side(c + 1);
    u(c) = u(c + 1);
  }
  // Restore triangularity with Givens rotations on rows (c, c+1), applied to Q1's columns.
  for (int c = k; c + 1 < q; ++c) {
    const double a = R(c, c);
    const double b = R(c + 1, c);
    const double h = std::hypot(a, b);
    if (h == 0.0) continue;
    const double cs = a / h;
    const double sn = b / h;
    R(c, c) = h;
    R(c + 1, c) = 0.0;
    for (int col = c + 1; col + 1 < q; ++col) {
      const double r0 = R(c, col);
      const double r1 = R(c + 1, col);
      R(c, col) = cs * r0 + sn * r1;
      R(c + 1, col) = -sn * r0 + cs * r1;
    }
    double* q0 = Q1.col(c).data();
    double* q1 = Q1.col(c + 1).data();
    for (int a2 = 0; a2 < nr; ++a2) {
      const double e0 = q0[a2];
      const double e1 = q1[a2];
      q0[a2] = cs * e0 + sn * e1;
      q1[a2] = -sn * e0 + cs * e1;
    }
  }
  --q;
}

bool Solver::Impl::AddToFactorization(int code, int side) {
  const double v2 = SolveNormal(code, side);
  const double w2 = Project();
  if (!(w2 > kDependence * kDependence * v2)) return false;
  Append(code, side, 0.0, w2);
  return true;
}

void Solver::Impl::ComputeGradientTransform() {
  auto gg = gt.head(nr);
  gg = g.head(nr);
  L.topLeftCorner(nr, nr).triangularView<Eigen::Lower>().solveInPlace(gg);
}

void Solver::Impl::SolveEqualityKkt(const Eigen::VectorXd& transformed_gradient,
                                    Eigen::VectorXd* rhs, Eigen::VectorXd* x_out,
                                    Eigen::VectorXd* u_out) {
  auto xx = x_out->head(nr);
  xx = -transformed_gradient.head(nr);
  if (q > 0) {
    auto b = rhs->head(q);
    auto Rq = R.topLeftCorner(q, q);
    Rq.triangularView<Eigen::Upper>().transpose().solveInPlace(b);  // b ← R⁻ᵀ b
    auto Q = Q1.topLeftCorner(nr, q);
    auto c = cq.head(q);
    c.noalias() = Q.transpose() * transformed_gradient.head(nr);
    c += b;  // c = R⁻ᵀb + Q1ᵀ L⁻¹g
    xx.noalias() += Q * c;
    auto uu = u_out->head(q);
    uu = c;
    Rq.triangularView<Eigen::Upper>().solveInPlace(uu);
  }
  L.topLeftCorner(nr, nr).triangularView<Eigen::Lower>().transpose().solveInPlace(xx);
}

void Solver::Impl::SolveOnActiveSet() {
  for (int k = 0; k < q; ++k) bq(k) = Rhs(act_code(k), act_side(k));
  SolveEqualityKkt(gt, &bq, &x, &u);
}

void Solver::Impl::Refine(const Problem& p) {
  // Stationarity residual rd = (H + ρI)x + g − N u and active-side residual rp = b − Nᵀx, in
  // reduced coordinates, from the original H; the correction solves the same equality KKT
  // system with (g, b) := (rd, rp).
  if (nr == 0) return;
  for (int j = 0; j < n; ++j) {
    const int a = reduced_of(j);
    full_x(j) = a >= 0 ? x(a) : p.lb(j);
  }
  auto hx = full_hx.head(n);
  hx.noalias() = p.H * full_x.head(n);
  for (int a = 0; a < nr; ++a) {
    const int j = free_index(a);
    rd(a) = hx(j) + p.g(j) + (g(a) - g0(a)) + rho * x(a);
  }
  for (int k = 0; k < q; ++k) {
    const int code = act_code(k);
    const double scaled = Sigma(act_side(k)) * u(k);
    if (code < nr) {
      rd(code) -= scaled;
    } else {
      const int i = code - nr;
      for (int e = row_start(i); e < row_start(i + 1); ++e) rd(row_col(e)) -= scaled * row_val(e);
    }
    bq(k) = Rhs(code, act_side(k)) - NormalDot(code, act_side(k), x.data());
  }
  L.topLeftCorner(nr, nr).triangularView<Eigen::Lower>().solveInPlace(rd.head(nr));
  SolveEqualityKkt(rd, &bq, &dx, &du);
  x.head(nr) += dx.head(nr);
  u.head(q) += du.head(q);
}

bool Solver::Impl::DropNegativeMultipliers(int* iterations) {
  // All sides with negative multipliers leave together (last first, so that indices stay valid
  // and fewer Givens rotations are needed), then x and u are recomputed; repeat until none.
  bool changed = false;
  while (true) {
    bool dropped = false;
    for (int k = q - 1; k >= 0; --k) {
      if (act_side(k) != kEquality && u(k) < -settings.dual_tolerance) {
        Drop(k);
        ++*iterations;
        dropped = true;
      }
    }
    if (!dropped) return changed;
    SolveOnActiveSet();
    changed = true;
  }
}

Status Solver::Impl::RunDual(int* iterations) {
  const double tol = settings.primal_tolerance;
  const double* xd = x.data();
  while (true) {
    // Most violated inactive side (violation scaled by the row norm).
    int p_code = -1, p_side = 0;
    double best = 0.0, p_slack = 0.0;
    for (int a = 0; a < nr; ++a) {
      if (bound_state(a) != 0) continue;
      const double lo = lb(a) - xd[a];
      const double hi = xd[a] - ub(a);
      if (lo > tol && lo > best && HasBound(lb(a))) {
        best = lo; p_code = a; p_side = kLower; p_slack = -lo;
      } else if (hi > tol && hi > best && HasBound(ub(a))) {
        best = hi; p_code = a; p_side = kUpper; p_slack = -hi;
      }
    }
    for (int i = 0; i < m; ++i) {
      if (row_state(i) != 0 || row_kind(i) != static_cast<int>(RowKind::kInequality)) continue;
      double ax = 0.0;
      for (int k = row_start(i); k < row_start(i + 1); ++k) ax += row_val(k) * xd[row_col(k)];
      const double lo = row_lb(i) - ax;
      const double hi = ax - row_ub(i);
      if (lo > tol && HasBound(row_lb(i)) && lo * row_inv_norm(i) > best) {
        best = lo * row_inv_norm(i); p_code = nr + i; p_side = kLower; p_slack = -lo;
      } else if (hi > tol && HasBound(row_ub(i)) && hi * row_inv_norm(i) > best) {
        best = hi * row_inv_norm(i); p_code = nr + i; p_side = kUpper; p_slack = -hi;
      }
    }
    if (p_code < 0) return Status::kOptimal;

    const double v2 = SolveNormal(p_code, p_side);
    double u_p = 0.0;
    while (true) {
      if (*iterations >= settings.max_iterations) return Status::kMaxIterations;
      ++*iterations;
      const double w2 = Project();
      const bool dependent = !(w2 > kDependence * kDependence * v2);
      // Dual step direction r = R⁻¹ d1 and the first active inequality it drives to zero.
      int block = -1;
      double t1 = kInf;
      if (q > 0) {
        auto rr = r.head(q);
        rr = d1.head(q);
        R.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(rr);
        const double r_floor = kBlockingRatio * std::max(1.0, rr.cwiseAbs().maxCoeff());
        for (int k = 0; k < q; ++k) {
          if (act_side(k) == kEquality || rr(k) <= r_floor) continue;
          const double ratio = std::max(u(k), 0.0) / rr(k);  // rounding may leave u(k) ≈ −0
          if (ratio < t1) {
            t1 = ratio;
            block = k;
          }
        }
      }
      const double t2 = dependent ? kInf : std::max(-p_slack, 0.0) / w2;
      if (block < 0 && dependent) return Status::kInfeasible;
      const double t = std::min(t1, t2);
      if (q > 0) u.head(q) -= t * r.head(q);
      u_p += t;
      if (!dependent) {
        auto zz = z.head(nr);
        zz = w.head(nr);
        L.topLeftCorner(nr, nr).triangularView<Eigen::Lower>().transpose().solveInPlace(zz);
        x.head(nr) += t * zz;
        p_slack += t * w2;
      }
      if (t2 <= t1) {
        Append(p_code, p_side, u_p, w2);
        break;
      }
      u(block) = 0.0;
      Drop(block);
    }
  }
}

bool Solver::Impl::IsUnboundedDirection(const Problem& p, const double* d) const {
  // d is a direction in reduced coordinates with max |d_a| = 1.
  double gd = 0.0;
  for (int a = 0; a < nr; ++a) gd += g0(a) * d[a];
  if (!(gd < -settings.dual_tolerance)) return false;
  double hscale = 1e-300;
  for (int a = 0; a < nr; ++a) hscale = std::max(hscale, std::abs(p.H(free_index(a), free_index(a))));
  for (int a = 0; a < nr; ++a) {
    double hd = 0.0;
    for (int b = 0; b < nr; ++b) hd += p.H(free_index(a), free_index(b)) * d[b];
    if (std::abs(hd) > 1e-8 * std::max(1.0, hscale)) return false;
  }
  const double tol = 1e-9;
  for (int a = 0; a < nr; ++a) {
    if (HasBound(lb(a)) && d[a] < -tol) return false;
    if (HasBound(ub(a)) && d[a] > tol) return false;
  }
  for (int i = 0; i < m; ++i) {
    if (row_kind(i) == static_cast<int>(RowKind::kIgnored)) continue;
    double ad = 0.0;
    for (int k = row_start(i); k < row_start(i + 1); ++k) ad += row_val(k) * d[row_col(k)];
    const double scaled = ad * row_inv_norm(i);
    if (HasBound(row_lb(i)) && scaled < -tol) return false;
    if (HasBound(row_ub(i)) && scaled > tol) return false;
  }
  return true;
}

Status Solver::Impl::RunProximal(const Problem& p, int* iterations) {
  // Outer proximal-point iterations x_{k+1} = argmin f(x) + ρ/2‖x − x_k‖² over the feasible set;
  // each is a strictly convex QP with Hessian H + ρI (already factorised) and gradient
  // g − ρ x_k, warm-started from the previous active set (its factorisation does not change).
  auto xp = x_prev.head(nr);
  auto dp = delta_prev.head(nr);
  xp.setZero();
  bool have_delta = false;
  for (int outer = 0; outer < kMaxProximalIterations; ++outer) {
    g.head(nr) = g0.head(nr) - rho * xp;
    ComputeGradientTransform();
    SolveOnActiveSet();
    DropNegativeMultipliers(iterations);
    const Status status = RunDual(iterations);
    if (status != Status::kOptimal) return status;
    auto delta = w.head(nr);  // w is free between inner solves
    delta = x.head(nr) - xp;
    const double step = nr > 0 ? delta.lpNorm<Eigen::Infinity>() : 0.0;
    if (rho * step <= 0.1 * settings.dual_tolerance) return Status::kOptimal;
    if (have_delta && (delta - dp).lpNorm<Eigen::Infinity>() <= 1e-6 * step) {
      auto dir = z.head(nr);
      dir = delta / step;
      if (IsUnboundedDirection(p, dir.data())) return Status::kUnbounded;
    }
    dp = delta;
    have_delta = true;
    xp = x.head(nr);
  }
  return Status::kMaxIterations;
}

Status Solver::Impl::Solve(const Problem& problem, const WarmStart* warm, Result* result) {
  int iterations = 0;
  q = 0;
  Status status = Validate(problem, warm) ? Reduce(problem) : Status::kInvalidInput;
  if (status == Status::kInvalidInput) {
    // Nothing of the result is written but its status; no active set is reported.
    n = m = nr = 0;
    last_n = last_m = 0;
    result->status = Status::kInvalidInput;
    result->iterations = 0;
    return Status::kInvalidInput;
  }
  if (status != Status::kOptimal) {
    WriteResult(problem, status, iterations, result);
    return status;
  }
  semidefinite = false;
  rho = 0.0;
  if (!Factorize(problem, 0.0)) {
    semidefinite = true;
    double max_diag = 0.0;
    for (int a = 0; a < nr; ++a) {
      max_diag = std::max(max_diag, problem.H(free_index(a), free_index(a)));
    }
    rho = std::max(kProximalWeight * max_diag, 1e-9);
    if (!Factorize(problem, rho)) {
      WriteResult(problem, Status::kNumericalFailure, iterations, result);
      return Status::kNumericalFailure;
    }
  }
  g.head(nr) = g0.head(nr);

  // Equality rows first; rows dependent on earlier ones are checked for consistency.
  bool any_redundant = false;
  for (int i = 0; i < m; ++i) {
    if (row_kind(i) != static_cast<int>(RowKind::kEquality)) continue;
    if (!AddToFactorization(nr + i, kEquality)) {
      row_kind(i) = static_cast<int>(RowKind::kRedundantEquality);
      any_redundant = true;
    }
  }
  ComputeGradientTransform();
  if (any_redundant) {
    SolveOnActiveSet();
    for (int i = 0; i < m; ++i) {
      if (row_kind(i) != static_cast<int>(RowKind::kRedundantEquality)) continue;
      const double residual = NormalDot(nr + i, kEquality, x.data()) - row_lb(i);
      if (std::abs(residual) > settings.primal_tolerance) {
        WriteResult(problem, Status::kInfeasible, iterations, result);
        return Status::kInfeasible;
      }
    }
  }
  // Warm start: the given sides become active (dependent ones skipped), then sides with
  // multipliers of the wrong sign are dropped until the point is dual feasible.
  if (warm != nullptr && warm->bounds_active.size() == n && warm->rows_active.size() == m) {
    for (int j = 0; j < n; ++j) {
      const int a = reduced_of(j);
      const int s = warm->bounds_active(j);
      if (a < 0 || (s != kLower && s != kUpper) || q >= nr) continue;
      if (!HasBound(s == kLower ? lb(a) : ub(a))) continue;
      AddToFactorization(a, s);
    }
    for (int i = 0; i < m; ++i) {
      const int s = warm->rows_active(i);
      if ((s != kLower && s != kUpper) || q >= nr ||
          row_kind(i) != static_cast<int>(RowKind::kInequality)) {
        continue;
      }
      if (!HasBound(s == kLower ? row_lb(i) : row_ub(i))) continue;
      AddToFactorization(nr + i, s);
    }
  }
  SolveOnActiveSet();
  DropNegativeMultipliers(&iterations);

  if (semidefinite) {
    status = RunProximal(problem, &iterations);
  } else {
    status = RunDual(&iterations);
  }
  if (status == Status::kOptimal) {
    SolveOnActiveSet();  // x, u afresh from the final factorisation, then one refinement step
    Refine(problem);
  }
  WriteResult(problem, status, iterations, result);
  return status;
}

void Solver::Impl::WriteResult(const Problem& problem, Status status, int iterations,
                               Result* result) {
  if (result->x.size() != n) result->x.resize(n);
  if (result->y.size() != m) result->y.resize(m);
  if (result->z.size() != n) result->z.resize(n);
  result->status = status;
  result->iterations = iterations;
  last_n = n;
  last_m = m;
  for (int j = 0; j < n; ++j) last_bound_state(j) = 0;
  for (int i = 0; i < m; ++i) last_row_state(i) = 0;
  if (status == Status::kInvalidInput) return;
  const bool have_point = status == Status::kOptimal || status == Status::kMaxIterations ||
                          status == Status::kUnbounded;
  result->z.setZero();
  result->y.setZero();
  if (!have_point) {
    // No meaningful iterate: report the bound-projected origin and zero multipliers.
    for (int j = 0; j < n; ++j) {
      result->x(j) = std::clamp(0.0, problem.lb(j), problem.ub(j));
    }
  } else {
    for (int j = 0; j < n; ++j) {
      const int a = reduced_of(j);
      result->x(j) = a >= 0 ? x(a) : problem.lb(j);
    }
    // Hx + g = N u with n = σ·a for each active side; y, z = −(σ·u) per the header convention.
    for (int k = 0; k < q; ++k) {
      const int code = act_code(k);
      const double mult = -Sigma(act_side(k)) * u(k);
      if (code < nr) {
        result->z(free_index(code)) = mult;
      } else {
        result->y(code - nr) = mult;
      }
    }
    if (nr < n) {
      // Fixed variables: their multiplier closes the stationarity equation exactly.
      auto grad = kkt_scratch.head(n);
      grad.noalias() = problem.H * result->x;
      grad += problem.g;
      if (m > 0) grad.noalias() += problem.A.transpose() * result->y;
      for (int j = 0; j < n; ++j) {
        if (reduced_of(j) < 0) result->z(j) = -grad(j);
      }
    }
    for (int a = 0; a < nr; ++a) last_bound_state(free_index(a)) = bound_state(a);
    for (int j = 0; j < n; ++j) {
      if (reduced_of(j) < 0) last_bound_state(j) = kEquality;
    }
    for (int i = 0; i < m; ++i) {
      const int kind = row_kind(i);
      if (kind == static_cast<int>(RowKind::kEquality) ||
          kind == static_cast<int>(RowKind::kRedundantEquality)) {
        last_row_state(i) = kEquality;
      } else if (kind == static_cast<int>(RowKind::kInequality)) {
        last_row_state(i) = row_state(i);
      }
    }
  }
  // Honest residuals from the returned vectors, on the original problem.
  const KktResiduals res =
      ComputeKktResiduals(problem, result->x, result->y, result->z, kkt_scratch);
  result->objective = res.objective;
  result->primal_residual = res.primal;
  result->dual_residual = res.dual;
  result->complementarity = res.complementarity;
}

Solver::Solver(int max_n, int max_m, const Settings& settings)
    : impl_(new Impl(max_n, max_m, settings)) {}

Solver::~Solver() { delete impl_; }

Solver::Solver(Solver&& other) noexcept : impl_(std::exchange(other.impl_, nullptr)) {}

Solver& Solver::operator=(Solver&& other) noexcept {
  if (this != &other) {
    delete impl_;
    impl_ = std::exchange(other.impl_, nullptr);
  }
  return *this;
}

Status Solver::Solve(const Problem& problem, Result* result) {
  return impl_->Solve(problem, nullptr, result);
}

Status Solver::Solve(const Problem& problem, const WarmStart& warm, Result* result) {
  return impl_->Solve(problem, &warm, result);
}

const WarmStart& Solver::active_set() const {
  Impl& impl = *impl_;
  if (impl.active_set.bounds_active.size() != impl.last_n) {
    impl.active_set.bounds_active.resize(impl.last_n);
  }
  if (impl.active_set.rows_active.size() != impl.last_m) {
    impl.active_set.rows_active.resize(impl.last_m);
  }
  impl.active_set.bounds_active = impl.last_bound_state.head(impl.last_n);
  impl.active_set.rows_active = impl.last_row_state.head(impl.last_m);
  return impl.active_set;
}

}  // namespace tvmpc::qp
