// CARE solver: matrix-sign cold path, Newton–Kleinman warm path and the acceptance
// checks shared by both. Everything is a template on the sizes (N, M) so that the
// SDRE case n = 5, m = 2 runs on fixed-size Eigen types without heap allocation; the
// same code instantiated with Eigen::Dynamic serves every other size.
#include "math/care_solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace testbed::math {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSymmetryTol = 1e-12;  // relative asymmetry accepted in Q and R
constexpr double kPsdTol = 1e-12;       // relative negative eigenvalue accepted in Q
// The sign iteration stops once an update changes H by less than this (relative,
// 1-norm). Convergence is quadratic there, so the last iterate is accurate to about the
// square of it; the Newton refinement that follows restores full accuracy anyway.
constexpr double kSignTol = 1e-7;
// Below this relative change the determinant scaling is switched off: it only slows the
// final, quadratically convergent phase.
constexpr double kSignScalingOff = 1e-2;
// Newton stops early at this fraction of the acceptance tolerance; when rounding stalls
// it above that, any residual within the tolerance is accepted.
constexpr double kNewtonTargetFraction = 1e-2;
// A chord step is taken when its predicted residual r²/r₋ (see Newton) is below this
// multiple of the target. On the SDRE trajectory the actual residual is 1-15× the
// prediction; 1e-2, 0.1, 0.3 and 1 were compared by full-step counts (1 fewest).
constexpr double kChordMargin = 1.0;

constexpr int Twice(int n) { return n == Eigen::Dynamic ? Eigen::Dynamic : 2 * n; }
constexpr int Vech(int n) { return n == Eigen::Dynamic ? Eigen::Dynamic : n * (n + 1) / 2; }

template <int N, int M>
struct Types {
  using MatN = Eigen::Matrix<double, N, N>;
  using MatNM = Eigen::Matrix<double, N, M>;
  using MatMN = Eigen::Matrix<double, M, N>;
  using MatM = Eigen::Matrix<double, M, M>;
  using Mat2N = Eigen::Matrix<double, Twice(N), Twice(N)>;
  using Mat2NxN = Eigen::Matrix<double, Twice(N), N>;
};

// Validated problem data, with the derived quantities every stage needs.
template <int N, int M>
struct Problem {
  using T = Types<N, M>;
  typename T::MatN A, Q, G;
  typename T::MatNM B;
  typename T::MatM R;
  typename T::MatMN l_inv_bt;  // L⁻¹Bᵀ with R = LLᵀ: Y = L⁻¹BᵀP gives PGP = YᵀY
  typename T::MatMN r_inv_bt;  // R⁻¹Bᵀ: K = R⁻¹BᵀP
  double norm_a = 0, norm_b = 0, norm_g = 0, norm_q = 0;  // Frobenius norms
  double margin = 0;  // μ = stability_margin·(1 + ‖A‖_F + ‖G‖_F) (1/s)
  bool q_positive_definite = false;
  int n() const { return static_cast<int>(A.rows()); }
};

// Everything the solver hands back, on the template's own matrix types.
template <int N, int M>
struct Outcome {
  typename Types<N, M>::MatN P;
  typename Types<N, M>::MatMN K;
  CareStatus status = CareStatus::kNoConvergence;
  double relative_residual = 0;
  double max_closed_loop_real = 0;
  int iterations = 0;
  bool used_warm_start = false;
  bool closed_loop_real_is_bound = false;
};

bool ValidOptions(const CareOptions& o) {
  return std::isfinite(o.residual_tolerance) && o.residual_tolerance > 0 &&
         std::isfinite(o.stability_margin) && o.stability_margin >= 0 &&
         o.max_newton_iterations >= 0 && o.max_sign_iterations >= 0;
}

// All entries finite: x·0 is 0 for finite x and NaN for ±Inf and NaN, and a sum of exact
// zeros is exactly 0 (one pass; Eigen's allFinite makes two).
template <class Derived>
bool Finite(const Eigen::MatrixBase<Derived>& X) {
  return (X.array() * 0.0).sum() == 0.0;
}

template <class Derived>
bool NearlySymmetric(const Eigen::MatrixBase<Derived>& X) {
  const double scale = X.cwiseAbs().maxCoeff();
  return (X - X.transpose()).cwiseAbs().maxCoeff() <= kSymmetryTol * scale;
}

// Cholesky factor S = LLᵀ of a symmetric matrix, in plain loops (Eigen's LLT also
// estimates a norm and dispatches to general kernels, several times slower at n = 5).
// False unless every pivot is positive and finite.
template <class Mat>
bool Cholesky(const Mat& S, Mat* L) {
  const int n = static_cast<int>(S.rows());
  for (int j = 0; j < n; ++j) {
    double d = S(j, j);
    for (int k = 0; k < j; ++k) d -= (*L)(j, k) * (*L)(j, k);
    if (!(d > 0) || !std::isfinite(d)) return false;
    const double ljj = std::sqrt(d);
    (*L)(j, j) = ljj;
    const double inv = 1.0 / ljj;
    for (int i = j + 1; i < n; ++i) {
      double t = S(i, j);
      for (int k = 0; k < j; ++k) t -= (*L)(i, k) * (*L)(j, k);
      (*L)(i, j) = t * inv;
    }
  }
  return true;
}

// Square-root-free Cholesky S = L·diag(d)·Lᵀ (L unit lower triangular), in dot-product
// form on the lower triangle of S. Its rounding errors obey Cholesky's bound,
// L̂D̂L̂ᵀ = S + ΔS with |ΔS| ≤ γ_{n+1}|L̂|D̂|L̂ᵀ| (every entry is a sum of at most n
// products, with one more rounding in w or the division). It replaces Cholesky in the
// positive-definiteness checks: without the chain of square roots the warm solve's
// median is ~1.5% shorter. False unless every pivot is positive and finite; L's upper
// triangle is left unspecified.
template <class Mat, class Vec>
bool Ldlt(const Mat& S, Mat* L, Vec* d) {
  const int n = static_cast<int>(S.rows());
  Vec w(n);  // row j of L times D
  for (int j = 0; j < n; ++j) {
    double dj = S(j, j);
    for (int k = 0; k < j; ++k) {
      w(k) = (*L)(j, k) * (*d)(k);
      dj -= (*L)(j, k) * w(k);
    }
    if (!(dj > 0) || !std::isfinite(dj)) return false;
    (*d)(j) = dj;
    (*L)(j, j) = 1.0;
    for (int i = j + 1; i < n; ++i) {
      double t = S(i, j);
      for (int k = 0; k < j; ++k) t -= (*L)(i, k) * w(k);
      (*L)(i, j) = t / dj;
    }
  }
  return true;
}

template <class Mat>
bool PositiveDefinite(const Mat& S) {
  Mat L(S.rows(), S.cols());
  Eigen::Matrix<double, Mat::RowsAtCompileTime, 1> d(S.rows());
  return Ldlt(S, &L, &d);
}

// ‖R⁻¹‖_F² for R = L·diag(d)^{1/2} (Ldlt's factors): Σᵢ Σⱼ (L⁻¹)ᵢⱼ² / dᵢ, by column-wise
// forward substitution (L has a unit diagonal).
template <class Mat, class Vec>
double InverseSquaredNorm(const Mat& L, const Vec& d) {
  const int n = static_cast<int>(L.rows());
  double total = 0;
  for (int c = 0; c < n; ++c) {  // column c of L⁻¹, entries c..n−1
    Eigen::Matrix<double, Mat::RowsAtCompileTime, 1> y(n);
    for (int i = c; i < n; ++i) {
      double t = i == c ? 1.0 : 0.0;
      for (int k = c; k < i; ++k) t -= L(i, k) * y(k);
      y(i) = t;
      total += t * t / d(i);
    }
  }
  return total;
}

// Y ← L⁻¹Y and Y ← L⁻ᵀY for the Cholesky factor L of R (m×m, m tiny): plain loops,
// since Eigen's triangular solve dispatches to a general blocked kernel.
template <class MatM, class MatMN>
void SolveLower(const MatM& L, MatMN* Y) {
  const int m = static_cast<int>(L.rows());
  const Eigen::Matrix<double, MatM::RowsAtCompileTime, 1> inv = L.diagonal().cwiseInverse();
  for (int j = 0; j < Y->cols(); ++j)
    for (int i = 0; i < m; ++i) {
      double t = (*Y)(i, j);
      for (int k = 0; k < i; ++k) t -= L(i, k) * (*Y)(k, j);
      (*Y)(i, j) = t * inv(i);
    }
}

template <class MatM, class MatMN>
void SolveLowerTransposed(const MatM& L, MatMN* Y) {
  const int m = static_cast<int>(L.rows());
  const Eigen::Matrix<double, MatM::RowsAtCompileTime, 1> inv = L.diagonal().cwiseInverse();
  for (int j = 0; j < Y->cols(); ++j)
    for (int i = m - 1; i >= 0; --i) {
      double t = (*Y)(i, j);
      for (int k = i + 1; k < m; ++k) t -= L(k, i) * (*Y)(k, j);
      (*Y)(i, j) = t * inv(i);
    }
}

// Q ⪰ 0 up to kPsdTol: exact for diagonal Q, a shifted LDLᵀ otherwise. Also tells
// whether Q ≻ 0 (diagonal: all entries positive; else an unshifted LDLᵀ succeeds).
template <class MatN>
bool PositiveSemidefinite(const MatN& Q, bool* definite) {
  const int n = static_cast<int>(Q.rows());
  bool diagonal = true;
  for (int j = 0; j < n && diagonal; ++j)
    for (int i = 0; i < n; ++i)
      if (i != j && Q(i, j) != 0.0) { diagonal = false; break; }
  if (diagonal) {
    *definite = (Q.diagonal().array() > 0.0).all();
    return (Q.diagonal().array() >= 0.0).all();
  }
  *definite = PositiveDefinite(Q);
  if (*definite) return true;
  MatN shifted = Q;
  shifted.diagonal().array() += kPsdTol * Q.norm() + std::numeric_limits<double>::min();
  return PositiveDefinite(shifted);
}

// Checks the inputs (sizes already match the template) and fills the problem.
template <int N, int M, class DA, class DB, class DQ, class DR>
bool BuildProblem(const DA& A, const DB& B, const DQ& Q, const DR& R,
                  const CareOptions& options, Problem<N, M>* p) {
  if (!ValidOptions(options)) return false;
  if (!Finite(A) || !Finite(B) || !Finite(Q) || !Finite(R)) return false;
  if (!NearlySymmetric(Q) || !NearlySymmetric(R)) return false;
  p->A = A;
  p->B = B;
  p->Q = 0.5 * (Q + Q.transpose());
  p->R = 0.5 * (R + R.transpose());
  if (!PositiveSemidefinite(p->Q, &p->q_positive_definite)) return false;
  typename Types<N, M>::MatM L(p->R.rows(), p->R.cols());
  if (!Cholesky(p->R, &L)) return false;
  p->l_inv_bt = p->B.transpose();
  SolveLower(L, &p->l_inv_bt);
  p->r_inv_bt = p->l_inv_bt;
  SolveLowerTransposed(L, &p->r_inv_bt);
  // G = Yᵀ Y with Y = L⁻¹ Bᵀ: symmetric PSD by construction.
  const typename Types<N, M>::MatMN& Y = p->l_inv_bt;
  p->G.noalias() = Y.transpose() * Y;
  p->G = 0.5 * (p->G + p->G.transpose()).eval();
  if (!Finite(p->G) || !Finite(p->r_inv_bt)) return false;  // R numerically singular
  p->norm_a = p->A.norm();
  p->norm_b = p->B.norm();
  p->norm_g = p->G.norm();
  p->norm_q = p->Q.norm();
  p->margin = options.stability_margin * (1.0 + p->norm_a + p->norm_g);
  return true;
}

// Everything Newton needs at one iterate P: F(P) = AᵀP + PA − PGP + Q (symmetrised), its
// relative residual (CareOptions), K = R⁻¹BᵀP and A − BK. PGP is formed as YᵀY with
// Y = L⁻¹BᵀP (R = LLᵀ), never as (PG)P: when BᵀP is much smaller than ‖B‖‖P‖
// (ill-conditioned problems, huge P) the explicit product loses orders of magnitude to
// cancellation and sets a residual floor far above rounding level.
template <int N, int M>
struct Iterate {
  typename Types<N, M>::MatN P, F, Acl;
  typename Types<N, M>::MatMN K;
  double residual = kInf;
};

template <int N, int M>
void Evaluate(const Problem<N, M>& p, Iterate<N, M>* x) {
  using T = Types<N, M>;
  typename T::MatMN Y;
  Y.noalias() = p.l_inv_bt * x->P;
  x->K.noalias() = p.r_inv_bt * x->P;
  typename T::MatN PA, PGP;
  PA.noalias() = x->P * p.A;
  PGP.noalias() = Y.transpose() * Y;
  x->F = PA.transpose() + PA + p.Q - 0.5 * (PGP + PGP.transpose());
  x->Acl = p.A;
  x->Acl.noalias() -= p.B * x->K;
  const double den = 2.0 * PA.norm() + PGP.norm() + p.norm_q;  // ‖AᵀP‖ = ‖PA‖, P = Pᵀ
  const double num = x->F.norm();
  x->residual = den > 0 ? num / den : (num == 0 ? 0.0 : kInf);
}

// Two doubles that the compiler keeps in one SSE register. The row updates of the
// elimination below go through whole, 16-byte aligned pairs (a plain scalar version was
// about 1.5× slower; loads that span two recent 8-byte stores also defeat store-to-load
// forwarding, so only assembly and back substitution touch single lanes).
#if defined(__GNUC__) || defined(__clang__)
typedef double Pair __attribute__((vector_size(16)));
inline Pair Splat(double x) { return Pair{x, x}; }
#else
struct Pair {
  double v[2];
  double& operator[](int i) { return v[i]; }
  double operator[](int i) const { return v[i]; }
  Pair& operator-=(const Pair& o) { v[0] -= o.v[0]; v[1] -= o.v[1]; return *this; }
};
inline Pair operator*(const Pair& a, const Pair& b) {
  return Pair{{a.v[0] * b.v[0], a.v[1] * b.v[1]}};
}
inline Pair Splat(double x) { return Pair{{x, x}}; }
#endif

// Index of the unknown X(i, j) = X(j, i) in the packed upper triangle (row by row).
constexpr int VechIndex(int i, int j, int n) {
  if (i > j) std::swap(i, j);
  return i * n - i * (i - 1) / 2 + (j - i);
}

// Solver for the Lyapunov equation MᵀX + XM = C on symmetric X, as the n(n+1)/2 linear
// system of its symmetric Kronecker form, by Gaussian elimination with partial pivoting.
// For n ≤ 12 this is cheaper than Bartels–Stewart (no Schur decomposition).
//
// Newton solves a sequence of these with M = A − BK: the rows of M where B is zero are
// rows of A, the same in every step. The columns of the unknowns X(i, j) with i and j both
// such "fixed" rows then hold entries of A only, so the first elimination steps (those
// columns, ordered first) choose the same pivots and multipliers in every step: they are
// done once (Prepare) and only replayed on the other ("free") columns. It is the same
// elimination with partial pivoting as on the whole matrix, with the unknowns in another
// order. For the SDRE pair (B = [0; I₂]) 6 of the 15 columns are fixed and sparse, which
// leaves a 9×9 elimination per step. Fixed n: all storage on the stack.
template <int N>
class LyapunovSolver {
 public:
  static constexpr int kV = Vech(N);
  using MatN = Eigen::Matrix<double, N, N>;
  using RowMask = Eigen::Matrix<bool, N, 1>;

  // fixed(i): row i of M is the same in every Solve (the caller's promise).
  LyapunovSolver(int n, const RowMask& fixed) {
    if constexpr (N == Eigen::Dynamic) {
      own_layout_ = MakeLayout(n, fixed);
      layout_ = &own_layout_;
    } else {
      layout_ = &CachedLayout(fixed);
    }
    const Layout& s = *layout_;
    Resize(&fixed_, static_cast<size_t>(s.v) * std::max(s.nz, 1));
    Resize(&free_, static_cast<size_t>(s.v) * s.free_pairs);
    Resize(&base_, static_cast<size_t>(s.v) * s.free_pairs);
    Resize(&perm_, s.v);
    Resize(&prepared_perm_, s.v);
    Resize(&inverse_pivot_, s.v);
    Resize(&replay_, static_cast<size_t>(s.v) * std::max(s.nz, 1));
    Resize(&free_replay_, static_cast<size_t>(s.v) * s.v);
  }

  // False when the operator is singular to working precision (M has eigenvalues with
  // λᵢ + λⱼ ≈ 0) or the data are not finite. The first call also prepares the fixed part.
  bool Solve(const MatN& M, const MatN& C, MatN* X) {
    if (IsSdreShape()) return SolveShaped<kSdreV, kSdreNz, kSdreFreePairs>(M, C, X);
    return SolveShaped<0, 0, 0>(M, C, X);
  }

  // The same operator as the last successful Solve, a new right-hand side: only the
  // recorded elimination is applied to C, then back substitution (a chord step's solve).
  // Leaves the factorisation untouched, so a later solve may use it too (const).
  bool SolveAgain(const MatN& C, MatN* X) const {
    if (!factored_) return false;
    const Layout& s = *layout_;
    Storage<double, kFixedV> rhs;  // by block (equation), as the rows of free_
    Resize(&rhs, s.v);
    for (int e = 0; e < s.v; ++e) rhs[e] = C.data()[s.rhs_terms[e].source];  // block e's
    const auto apply = [&](const Multiplier& m) { rhs[m.row] -= m.factor * rhs[m.pivot]; };
    std::for_each(replay_.begin(), replay_.begin() + replay_count_, apply);
    std::for_each(free_replay_.begin(), free_replay_.begin() + free_replay_count_, apply);
    if (IsSdreShape()) return BackSubstitute<kSdreV, kSdreNz, kSdreFreePairs>(rhs.data(), 1, X);
    return BackSubstitute<0, 0, 0>(rhs.data(), 1, X);
  }

  bool factored() const { return factored_; }  // SolveAgain may run

  // Whether `other` is a solver of the same equation shape (n and fixed rows), so that its
  // factorisation may stand in for this one's in a chord step.
  bool SameShape(const LyapunovSolver& other) const {
    if constexpr (N == Eigen::Dynamic) return false;  // layouts are per object there
    return layout_ == other.layout_;
  }

 private:
  // The SDRE pair's shape (n = 5, three rows of B zero): its kernels are instantiated with
  // these sizes as constants, so that the compiler unrolls their short loops.
  static constexpr int kSdreV = 15, kSdreNz = 6, kSdreFreePairs = 5;
  bool IsSdreShape() const {
    if constexpr (N != 5) return false;
    return layout_->nz == kSdreNz;
  }

  // Sizes as template constants when V > 0, else from the layout.
  template <int V, int NZ, int FP>
  bool SolveShaped(const MatN& M, const MatN& C, MatN* X) {
    factored_ = false;
    if (!prepared_) Prepare<V, NZ, FP>(M);
    // Every coefficient is a sum of at most two entries of M.
    const double scale = 2.0 * M.cwiseAbs().maxCoeff();
    if (!(scale > 0) || !std::isfinite(scale)) return false;
    const double tiny = layout_->v * kEps * scale;
    if (!(min_fixed_pivot_ > tiny)) return false;
    Assemble<V, NZ, FP>(M, C);
    if (!EliminateFree<V, NZ, FP>(tiny)) return false;
    factored_ = true;
    const Layout& s = *layout_;  // the right-hand side is free_'s column v − nz
    return BackSubstitute<V, NZ, FP>(FreeDoubles() + (s.v - s.nz), 2 * s.free_pairs, X);
  }

  struct Term { int dest, source; };                     // dest += M.data()[source]
  struct Multiplier { int row, pivot; double factor; };  // blocks: row −= factor · pivot

  // Where every coefficient of the operator goes; depends on n and the mask only. Block e
  // is equation (k, l) in packed order; its fixed columns are fixed_[e·nz + c], its free
  // columns and right-hand side (column v) the doubles of free_ from e·2·free_pairs.
  struct Layout {
    int n = 0, v = 0, nz = 0, free_pairs = 0;
    Eigen::Matrix<int, N, N> column;  // unknown X(i, j) → column
    std::vector<Term> fixed_terms;    // from fixed rows of M into fixed columns
    std::vector<Term> base_terms;     // from fixed rows of M into free columns
    std::vector<Term> varying_terms;  // from the other rows of M (free columns)
    std::vector<Term> rhs_terms;      // C(k, l) into column v, block e's at [e]
  };

  // Row (k, l) of the operator: (MᵀX + XM)(k, l) = Σ_q M(q,k) X(q,l) + Σ_q X(k,q) M(q,l).
  static Layout MakeLayout(int n, const RowMask& fixed) {
    Layout s;
    s.n = n;
    s.v = n * (n + 1) / 2;
    int fixed_rows = 0;
    for (int i = 0; i < n; ++i) fixed_rows += fixed(i) ? 1 : 0;
    s.nz = fixed_rows * (fixed_rows + 1) / 2;
    s.free_pairs = (s.v - s.nz + 2) / 2;  // free unknowns and the right-hand side
    s.column.resize(n, n);
    int fixed_col = 0, free_col = s.nz;  // fixed unknowns first, each group in packed order
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j)
        s.column(i, j) = s.column(j, i) = fixed(i) && fixed(j) ? fixed_col++ : free_col++;
    const int stride = 2 * s.free_pairs;
    const auto add = [&](int e, int c, int source, bool from_fixed_row) {
      if (c < s.nz) {
        s.fixed_terms.push_back({e * s.nz + c, source});
      } else {
        auto& terms = from_fixed_row ? s.base_terms : s.varying_terms;
        terms.push_back({e * stride + c - s.nz, source});
      }
    };
    for (int k = 0; k < n; ++k)
      for (int l = k; l < n; ++l) {
        const int e = VechIndex(k, l, n);
        for (int q = 0; q < n; ++q) {
          add(e, s.column(q, l), q + k * n, fixed(q));  // M(q, k), column-major
          add(e, s.column(k, q), q + l * n, fixed(q));  // M(q, l)
        }
        s.rhs_terms.push_back({e * stride + s.v - s.nz, k + l * n});
      }
    return s;
  }

  // Fixed n: every mask's layout is built once per process (thread-safe static).
  static const Layout& CachedLayout(const RowMask& fixed) {
    static const std::array<Layout, (1 << N)> layouts = [] {
      std::array<Layout, (1 << N)> all;
      for (int bits = 0; bits < (1 << N); ++bits) {
        RowMask mask;
        for (int i = 0; i < N; ++i) mask(i) = ((bits >> i) & 1) != 0;
        all[bits] = MakeLayout(N, mask);
      }
      return all;
    }();
    int bits = 0;
    for (int i = 0; i < N; ++i) bits |= fixed(i) ? (1 << i) : 0;
    return layouts[bits];
  }

  template <class Container>
  static void Resize(Container* c, size_t size) {
    if constexpr (kV == Eigen::Dynamic) c->resize(size);
  }

  double* FreeDoubles() { return reinterpret_cast<double*>(free_.data()); }
  const double* FreeDoubles() const { return reinterpret_cast<const double*>(free_.data()); }

  // Fills the fixed columns and the free columns' fixed part (base_) from M's fixed rows,
  // then eliminates the fixed columns.
  template <int V, int NZ, int FP>
  void Prepare(const MatN& M) {
    prepared_ = true;
    const Layout& s = *layout_;
    const int v = V > 0 ? V : s.v, nz = V > 0 ? NZ : s.nz, fp = V > 0 ? FP : s.free_pairs;
    std::fill(fixed_.begin(), fixed_.begin() + v * nz, 0.0);
    std::fill(base_.begin(), base_.begin() + v * fp, Splat(0.0));
    const double* m = M.data();
    double* base = reinterpret_cast<double*>(base_.data());
    for (const Term& t : s.fixed_terms) fixed_[t.dest] += m[t.source];
    for (const Term& t : s.base_terms) base[t.dest] += m[t.source];
    EliminateFixed<V, NZ>();
    std::copy(perm_.begin(), perm_.begin() + v, prepared_perm_.begin());
  }

  // The first nz steps of the elimination, on the fixed columns only. Records the
  // nonzero multipliers in step order for the free columns.
  template <int V, int NZ>
  void EliminateFixed() {
    const int v = V > 0 ? V : layout_->v, nz = V > 0 ? NZ : layout_->nz;
    for (int r = 0; r < v; ++r) perm_[r] = r;
    const auto row = [&](int position) { return fixed_.data() + perm_[position] * nz; };
    int count = 0;
    double min_pivot = kInf;
    for (int c = 0; c < nz; ++c) {
      int piv = c;
      double best = -1, pivot = 0;  // signed pivot kept, as in EliminateFree
      for (int r = c; r < v; ++r) {
        const double value = row(r)[c], a = std::abs(value);
        if (a > best) { best = a; piv = r; pivot = value; }
      }
      if (!(best > 0) || !std::isfinite(best)) { min_pivot = 0; break; }
      const double inv = 1.0 / pivot;
      min_pivot = std::min(min_pivot, best);
      std::swap(perm_[c], perm_[piv]);
      const double* pivot_row = row(c);
      inverse_pivot_[c] = inv;
      for (int r = c + 1; r < v; ++r) {
        double* target = row(r);
        const double f = target[c] * inv;
        if (f == 0.0) continue;
        for (int j = c + 1; j < nz; ++j) target[j] -= f * pivot_row[j];
        replay_[count++] = {perm_[r], perm_[c], f};
      }
    }
    replay_count_ = count;
    min_fixed_pivot_ = min_pivot;
  }

  // This step's free columns: the prepared base plus the terms of M's other rows, C in
  // the last column; then the prepared elimination steps applied to them.
  template <int V, int NZ, int FP>
  void Assemble(const MatN& M, const MatN& C) {
    const Layout& s = *layout_;
    const int v = V > 0 ? V : s.v, fp = V > 0 ? FP : s.free_pairs;
    std::copy(base_.begin(), base_.begin() + v * fp, free_.begin());
    double* free = FreeDoubles();
    for (const Term& t : s.varying_terms) free[t.dest] += M.data()[t.source];
    for (const Term& t : s.rhs_terms) free[t.dest] = C.data()[t.source];
    std::copy(prepared_perm_.begin(), prepared_perm_.begin() + v, perm_.begin());
    for (int i = 0; i < replay_count_; ++i) {
      const Multiplier& r = replay_[i];
      Pair* row = &free_[r.row * fp];
      const Pair* pivot_row = &free_[r.pivot * fp];
      const Pair f = Splat(r.factor);
      for (int j = 0; j < fp; ++j) row[j] -= f * pivot_row[j];
    }
  }

  // The remaining steps with partial pivoting on the free columns, recording the nonzero
  // multipliers for SolveAgain. The next column's pivot is searched while that column is
  // updated, and zero multipliers are skipped (the Kronecker matrix starts sparse).
  template <int V, int NZ, int FP>
  bool EliminateFree(double tiny) {
    const int v = V > 0 ? V : layout_->v, nz = V > 0 ? NZ : layout_->nz;
    const int fp = V > 0 ? FP : layout_->free_pairs;
    const auto row = [&](int position) { return free_.data() + perm_[position] * fp; };
    int count = 0;
    bool ok = true;
    // The search keeps the pivot's signed value, so that its division starts as soon as
    // the search ends instead of after the row swap and a reload through perm_.
    int piv = nz;
    double best = -1, pivot = 0;
    for (int r = nz; r < v; ++r) {
      const double value = row(r)[0][0], a = std::abs(value);
      if (a > best) { best = a; piv = r; pivot = value; }
    }
    for (int c = nz; c < v; ++c) {
      if (!(best > tiny)) { ok = false; break; }
      const double inv = 1.0 / pivot;
      std::swap(perm_[c], perm_[piv]);
      const int fc = c - nz;
      const Pair* pivot_row = row(c);
      inverse_pivot_[c] = inv;
      const int j0 = fc >> 1;  // pair holding column c; updating its other half is harmless
      const int next = c + 1 < v ? fc + 1 : fc;
      piv = c + 1;
      best = -1;
      for (int r = c + 1; r < v; ++r) {
        Pair* target = row(r);
        const double f = target[j0][fc & 1] * inv;
        if (f != 0.0) {
          const Pair fpair = Splat(f);
          for (int j = j0; j < fp; ++j) target[j] -= fpair * pivot_row[j];
          free_replay_[count++] = {perm_[r], perm_[c], f};
        }
        const double value = target[next >> 1][next & 1], a = std::abs(value);
        if (a > best) { best = a; piv = r; pivot = value; }
      }
    }
    free_replay_count_ = count;
    return ok;
  }

  // Back substitution, column-wise so that the updates are independent (a row-wise dot
  // product is one long chain of dependent subtractions). The eliminated right-hand side
  // of block b is rhs[b · rhs_stride].
  template <int V, int NZ, int FP>
  bool BackSubstitute(const double* rhs, int rhs_stride, MatN* X) const {
    const Layout& s = *layout_;
    const int v = V > 0 ? V : s.v, nz = V > 0 ? NZ : s.nz;
    const int stride = 2 * (V > 0 ? FP : s.free_pairs);
    const double* free = FreeDoubles();
    Storage<const double*, kFixedV> free_row, fixed_row;
    Resize(&free_row, v);
    Resize(&fixed_row, v);
    for (int r = 0; r < v; ++r) {
      free_row[r] = free + perm_[r] * stride;  // free column c at [c − nz]
      fixed_row[r] = fixed_.data() + perm_[r] * nz;
    }
    Eigen::Matrix<double, kV, 1> x(v);
    for (int r = 0; r < v; ++r) x[r] = rhs[perm_[r] * rhs_stride];
    // The updates use x[c] before its scaling, with the coefficient scaled instead: that
    // product does not wait for x[c], so each column adds one multiply and one subtraction
    // to the chain of dependent operations instead of two multiplies and a subtraction.
    for (int c = v - 1; c >= nz; --c) {
      const double xc = x[c], inv = inverse_pivot_[c];
      x[c] = xc * inv;
      for (int r = 0; r < c; ++r) x[r] -= (free_row[r][c - nz] * inv) * xc;
    }
    for (int c = nz - 1; c >= 0; --c) {
      const double xc = x[c], inv = inverse_pivot_[c];
      x[c] = xc * inv;
      for (int r = 0; r < c; ++r) x[r] -= (fixed_row[r][c] * inv) * xc;
    }
    if (!Finite(x)) return false;
    for (int i = 0; i < s.n; ++i)
      for (int j = i; j < s.n; ++j) (*X)(i, j) = (*X)(j, i) = x(s.column(i, j));
    return true;
  }

  template <class T, size_t Fixed>
  using Storage = std::conditional_t<kV == Eigen::Dynamic, std::vector<T>,
                                     std::array<T, (kV == Eigen::Dynamic ? 1 : Fixed)>>;
  static constexpr size_t kFixedV = kV == Eigen::Dynamic ? 1 : kV;

  const Layout* layout_ = nullptr;
  std::conditional_t<N == Eigen::Dynamic, Layout, char> own_layout_{};
  bool prepared_ = false;
  bool factored_ = false;        // the last Solve succeeded: SolveAgain may run
  double min_fixed_pivot_ = 0;   // smallest |pivot| of the prepared steps
  int replay_count_ = 0, free_replay_count_ = 0;
  // Left uninitialised (written before read): zero-filling them on every solve costs
  // more than a step of the elimination.
  Storage<double, kFixedV * kFixedV> fixed_;                 // fixed columns, per block
  Storage<Pair, kFixedV*((kFixedV + 2) / 2)> free_, base_;   // free columns and rhs
  Storage<int, kFixedV> perm_, prepared_perm_;               // position → block
  Storage<double, kFixedV> inverse_pivot_;
  Storage<Multiplier, kFixedV * kFixedV> replay_, free_replay_;
};

// Rigorous sufficient test that A − BK is Hurwitz with max Re λ ≤ −μ: P ≻ 0 and
// W = −(Acl + μI)ᵀP − P(Acl + μI) ≻ 0 (Lyapunov). Rounding is accounted for by shifting
// both matrices by bounds on (a) the error of the computed Acl, (b) the error of the
// computed products, (c) the backward error of the LDLᵀ factorisation (|ΔW| ≤
// γ_{n+1}|L||D||Lᵀ| = γ_{n+1}|R_W||R_Wᵀ| with R_W = LD^{1/2}, whose norm is at most
// γ_{n+1}·trace W). On success *bound receives a certified upper bound
// −μ − σ_min(R_W)²/(2 λ_max(P)) ≤ −μ, with λ_max(P) ≤ trace P and σ_min(R_W) ≥ 1/‖R_W⁻¹‖_F
// (the bound's own value is computed in floating point; its ≤ −μ part is rigorous).
// Inconclusive (false) does not mean unstable: the caller then computes eigenvalues.
template <int N, int M>
bool LyapunovCertificate(const Problem<N, M>& p, const typename Types<N, M>::MatN& P,
                         const typename Types<N, M>::MatMN& K,
                         const typename Types<N, M>::MatN& Acl, double mu, double* bound) {
  using MatN = typename Types<N, M>::MatN;
  const int n = p.n();
  const int m = static_cast<int>(p.B.cols());
  const double gamma = 4.0 * (n + 2) * kEps;
  const double trace_p = P.trace();
  if (!(trace_p > 0) || !std::isfinite(trace_p)) return false;
  MatN shifted = P;
  shifted.diagonal().array() -= gamma * trace_p;
  if (!PositiveDefinite(shifted)) return false;

  MatN L(n, n);
  L.noalias() = Acl.transpose() * P;
  MatN W = -(L + L.transpose()) - (2.0 * mu) * P;
  const double norm_p = P.norm();
  const double acl_err = (m + 2) * kEps * (p.norm_a + p.norm_b * K.norm());
  const double delta = gamma * (2.0 * Acl.norm() * norm_p + 2.0 * mu * norm_p +
                                std::abs(W.trace())) +
                       2.0 * acl_err * norm_p;
  W.diagonal().array() -= delta;
  MatN L_w(n, n);
  Eigen::Matrix<double, N, 1> d_w(n);
  if (!Ldlt(W, &L_w, &d_w)) return false;
  const double sigma2 = 1.0 / InverseSquaredNorm(L_w, d_w);
  *bound = -mu - sigma2 / (2.0 * trace_p);
  return std::isfinite(*bound);
}

template <class MatN>
double MaxRealEigenvalue(const MatN& Acl) {
  if (!Finite(Acl)) return kNaN;
  const Eigen::EigenSolver<MatN> es(Acl, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) return kNaN;
  return es.eigenvalues().real().maxCoeff();
}

// Closed loop Hurwitz with margin μ: certificate first (unless disabled), eigenvalues
// when it is inconclusive. Reports max Re λ (or its certified bound).
template <int N, int M>
bool ClosedLoopStable(const Problem<N, M>& p, const CareOptions& options,
                      const typename Types<N, M>::MatN& P,
                      const typename Types<N, M>::MatMN& K,
                      const typename Types<N, M>::MatN& Acl, double mu, double* max_real,
                      bool* is_bound) {
  if (!options.compute_closed_loop_eigenvalues &&
      LyapunovCertificate(p, P, K, Acl, mu, max_real)) {
    *is_bound = true;
    return true;
  }
  *is_bound = false;
  *max_real = MaxRealEigenvalue(Acl);
  return *max_real <= -mu;  // false for NaN
}

// Rows of B that are exactly zero: there A − BK equals A for every K.
template <class MatNM>
Eigen::Matrix<bool, MatNM::RowsAtCompileTime, 1> ZeroRows(const MatNM& B) {
  Eigen::Matrix<bool, MatNM::RowsAtCompileTime, 1> zero(B.rows());
  for (Eigen::Index i = 0; i < B.rows(); ++i) zero(i) = (B.row(i).array() == 0.0).all();
  return zero;
}

struct NewtonReport {
  bool converged = false;
  bool gate_failed = false;  // Kleinman gate (see Newton) rejected the start
  bool used_previous = false;  // the previous solve's operator gave the first step
  int iterations = 0;
  double residual = kInf;
};

// argmin over t ∈ [0, 2] of f(t) = ‖F + tV − t²W‖_F², a quartic: candidates are the end
// points and the real roots of f′ in the interval (found by bisection on sign changes
// over a fixed grid, which is plenty for a step length).
double ExactLineSearch(double ff, double fv, double vv, double fw, double vw, double ww) {
  const auto f = [&](double t) {
    return ff + 2 * t * fv + t * t * (vv - 2 * fw) - 2 * t * t * t * vw + t * t * t * t * ww;
  };
  const auto df = [&](double t) {
    return 2 * fv + 2 * t * (vv - 2 * fw) - 6 * t * t * vw + 4 * t * t * t * ww;
  };
  double best_t = 0, best_f = f(0);
  const auto consider = [&](double t) {
    const double v = f(t);
    if (v < best_f) { best_f = v; best_t = t; }
  };
  consider(1.0);
  consider(2.0);
  constexpr int kGrid = 8;
  for (int i = 0; i < kGrid; ++i) {
    double lo = 2.0 * i / kGrid, hi = 2.0 * (i + 1) / kGrid;
    double dlo = df(lo);
    if ((dlo < 0) == (df(hi) < 0)) continue;
    for (int k = 0; k < 40; ++k) {
      const double mid = 0.5 * (lo + hi);
      const double dm = df(mid);
      if ((dm < 0) == (dlo < 0)) { lo = mid; dlo = dm; } else { hi = mid; }
    }
    consider(0.5 * (lo + hi));
  }
  return best_t;
}

// Exact line search along a Newton correction D from iterate x (Acl and F of x).
template <int N, int M>
double LineSearchStep(const Problem<N, M>& p, const Iterate<N, M>& x,
                      const typename Types<N, M>::MatN& D) {
  using T = Types<N, M>;
  const int n = p.n();
  typename T::MatN V(n, n), W(n, n);
  V.noalias() = x.Acl.transpose() * D;
  V = (V + V.transpose()).eval();
  typename T::MatMN Z;  // ΔGΔ = ZᵀZ, Z = L⁻¹BᵀΔ (see Evaluate)
  Z.noalias() = p.l_inv_bt * D;
  W.noalias() = Z.transpose() * Z;
  return ExactLineSearch(x.F.squaredNorm(), x.F.cwiseProduct(V).sum(), V.squaredNorm(),
                         x.F.cwiseProduct(W).sum(), V.cwiseProduct(W).sum(), W.squaredNorm());
}

template <int N, int M>
Iterate<N, M> MakeIterate(const Problem<N, M>& p) {
  const int n = p.n(), m = static_cast<int>(p.B.cols());
  Iterate<N, M> x;
  x.P.resize(n, n);
  x.F.resize(n, n);
  x.Acl.resize(n, n);
  x.K.resize(m, n);
  return x;
}

// Newton's method on F(P) = 0 in correction form: (A−BK)ᵀΔ + Δ(A−BK) = −F(P), then
// P ← P + tΔ. This is Newton–Kleinman written so that each step solves for the
// correction, which keeps the accuracy set by the residual. t = 1 (plain Newton) unless
// the full step fails to halve the residual; then t comes from an exact line search on
// F(P + tΔ) = F + tL(Δ) − t²ΔGΔ (Benner–Byers), which keeps the residual decreasing in
// the slow phase of ill-conditioned problems.
// The last steps may be chord steps: the last factored operator on the new residual.
// After a step with residuals r₋ → r, a chord step leaves about r²/r₋ (its error is the
// product of the two last corrections, where Newton's is the square of the last), so it
// is taken only when that reaches the target: then it replaces a whole Newton step (a
// new elimination) by a back substitution. A chord step that does not decrease the
// residual is discarded for a Newton step. Chord steps from further out contract only
// ~100× per step on the SDRE problems, no cheaper per digit than Newton, and are not taken
// (taking them whenever two are predicted to finish measured no faster: tools/care_ab.sh).
// *x must be evaluated on entry; it is the best iterate on exit. *lyapunov (built for this
// problem's B) factors the steps' operators and holds the last one on exit.
// kleinman_gate (needs Q ≻ 0): stop unless the first full step P₁ = P₀ + Δ₀ is positive
// definite. P₁ solves (A−BK₀)ᵀP₁ + P₁(A−BK₀) = −(Q + K₀ᵀRK₀), so by Lyapunov's theorem
// P₁ ≻ 0 exactly when A − BK₀ is Hurwitz, i.e. when the start stabilises: the check
// Kleinman's convergence theorem needs, for the price of one LDLᵀ. (It only decides
// whether to continue; the answer itself is certified separately.)
// previous (may be null): the factored operator of the previous solve of a sequence. One
// chord step with it comes first, kept only when it lowers the residual. On the SDRE
// trajectory it takes the residual down ~5× (median) for the price of a back substitution,
// which is often what lets one full step and a chord finish instead of two full steps.
template <int N, int M>
NewtonReport Newton(const Problem<N, M>& p, const CareOptions& options, Iterate<N, M>* x,
                    LyapunovSolver<N>* lyapunov, const LyapunovSolver<N>* previous = nullptr,
                    bool kleinman_gate = false) {
  using T = Types<N, M>;
  const int n = p.n();
  const double tol = options.residual_tolerance;
  const double target = tol * kNewtonTargetFraction;
  typename T::MatN D(n, n);
  Iterate<N, M> other = MakeIterate(p);  // written before read
  Iterate<N, M>* cur = x;
  Iterate<N, M>* trial = &other;
  NewtonReport rep;
  int it = 0;
  if (previous != nullptr && previous->SameShape(*lyapunov) && cur->residual > target &&
      std::isfinite(cur->residual) && previous->SolveAgain(-cur->F, &D)) {
    it = 1;
    trial->P = cur->P + D;
    Evaluate(p, trial);
    if (trial->residual < cur->residual) {
      std::swap(cur, trial);
      rep.used_previous = true;
    }
  }
  // Residual before the last step when that was a full Newton or a chord step with the
  // current operator, else 0.
  double before_last_step = 0;
  bool first_full_step = true;
  for (;; ++it) {
    rep.iterations = it;
    rep.residual = cur->residual;
    if (!std::isfinite(cur->residual)) break;
    if (cur->residual <= target) {
      rep.converged = true;
      break;
    }
    if (it >= options.max_newton_iterations) break;
    const double r = cur->residual;
    if (r * r <= kChordMargin * target * before_last_step &&
        lyapunov->SolveAgain(-cur->F, &D)) {
      trial->P = cur->P + D;
      Evaluate(p, trial);
      if (trial->residual < r) {
        before_last_step = r;
        std::swap(cur, trial);
        continue;
      }
    }
    if (!lyapunov->Solve(cur->Acl, -cur->F, &D)) break;
    trial->P = cur->P + D;  // exactly symmetric: both terms are
    if (kleinman_gate && first_full_step && !PositiveDefinite(trial->P)) {
      rep.gate_failed = true;
      break;
    }
    first_full_step = false;
    Evaluate(p, trial);
    before_last_step = r;
    if (!(trial->residual <= 0.5 * r)) {
      before_last_step = 0;
      const double t = LineSearchStep(p, *cur, D);
      if (t == 0.0) break;  // no decrease along Δ: stalled at rounding level
      trial->P = cur->P + t * D;
      Evaluate(p, trial);
      if (!(trial->residual < r)) break;
    }
    std::swap(cur, trial);
  }
  if (cur != x) *x = *cur;
  // Budget exhausted or stalled: good enough when within the acceptance tolerance.
  rep.residual = x->residual;
  if (!rep.gate_failed) rep.converged = rep.converged || x->residual <= tol;
  return rep;
}

// Final acceptance of a candidate: symmetric, finite, Hurwitz with margin, residual.
template <int N, int M>
void Accept(const Problem<N, M>& p, const CareOptions& options, const Iterate<N, M>& x,
            Outcome<N, M>* out) {
  out->relative_residual = x.residual;
  out->P = x.P;
  out->K = x.K;
  if (!Finite(x.P) || !Finite(x.K) || !std::isfinite(x.residual)) {
    out->status = CareStatus::kNoConvergence;
  } else if (!ClosedLoopStable(p, options, x.P, x.K, x.Acl, p.margin,
                               &out->max_closed_loop_real, &out->closed_loop_real_is_bound)) {
    out->status = CareStatus::kNotStabilising;
  } else if (x.residual > options.residual_tolerance || x.P != x.P.transpose()) {
    out->status = CareStatus::kResidualTooLarge;
  } else {
    out->status = CareStatus::kOk;
  }
}

// Is there a Hamiltonian eigenvalue within a relative distance of the imaginary axis?
// Only used to classify a failed sign iteration.
template <class Mat2N>
bool HasNearImaginaryEigenvalue(const Mat2N& H) {
  if (!H.allFinite()) return true;
  const Eigen::EigenSolver<Mat2N> es(H, false);
  if (es.info() != Eigen::Success) return false;
  const double scale = H.norm();
  return (es.eigenvalues().real().cwiseAbs().array() <= 1e-6 * scale).any();
}

// Makes H exactly Hamiltonian ([E F; G −Eᵀ] with F, G symmetric), removing the drift
// rounding introduces into the sign iterates.
template <class Mat2N>
void ProjectHamiltonian(Mat2N* H, int n) {
  auto h11 = H->topLeftCorner(n, n);
  auto h22 = H->bottomRightCorner(n, n);
  h11 = 0.5 * (h11 - h22.transpose()).eval();
  h22 = -h11.transpose().eval();
  auto h12 = H->topRightCorner(n, n);
  auto h21 = H->bottomLeftCorner(n, n);
  h12 = 0.5 * (h12 + h12.transpose()).eval();
  h21 = 0.5 * (h21 + h21.transpose()).eval();
}

// Cold start: stable invariant subspace of H = [A, −G; −Q, −Aᵀ] from its matrix sign,
// by Newton's iteration H ← (H/c + c H⁻¹)/2 with determinant scaling c = |det H|^{1/2n}.
// The equation is first rescaled (P = γ P̃) so that the blocks γG and Q/γ have equal
// norms. With S = sign(H), (S + I)[I; P̃] = 0, i.e. [S12; S22 + I] P̃ = −[S11 + I; S21],
// solved in the least-squares sense (it is consistent, 2n×n, full rank iff the stable
// subspace is a graph).
template <int N, int M>
CareStatus SignFunctionSolve(const Problem<N, M>& p, const CareOptions& options,
                             typename Types<N, M>::MatN* P, int* iterations) {
  using T = Types<N, M>;
  const int n = p.n();
  const double gamma = (p.norm_q > 0 && p.norm_g > 0) ? std::sqrt(p.norm_q / p.norm_g) : 1.0;
  typename T::Mat2N H(2 * n, 2 * n);
  H.topLeftCorner(n, n) = p.A;
  H.topRightCorner(n, n) = -gamma * p.G;
  H.bottomLeftCorner(n, n) = -p.Q / gamma;
  H.bottomRightCorner(n, n) = -p.A.transpose();
  const typename T::Mat2N H0 = H;

  Eigen::PartialPivLU<typename T::Mat2N> lu(2 * n);
  typename T::Mat2N H_inv(2 * n, 2 * n);
  bool scaling = true, converged = false;
  int it = 0;
  while (it < options.max_sign_iterations) {
    ++it;
    lu.compute(H);
    const auto u = lu.matrixLU().diagonal().cwiseAbs();
    const double umax = u.maxCoeff();
    // A (numerically) singular iterate: H has eigenvalues at or next to 0, on the axis.
    if (!(u.minCoeff() > 2 * n * kEps * umax)) {
      *iterations = it;
      return CareStatus::kNotStabilising;
    }
    H_inv = lu.inverse();
    double c = 1.0;
    if (scaling) c = std::exp(u.array().log().sum() / (2.0 * n));
    if (!std::isfinite(c) || !(c > 0)) c = 1.0;
    typename T::Mat2N next = (0.5 / c) * H + (0.5 * c) * H_inv;
    ProjectHamiltonian(&next, n);
    if (!next.allFinite()) break;
    const double change = (next - H).template lpNorm<1>() / next.template lpNorm<1>();
    H = next;
    if (change < kSignScalingOff) scaling = false;
    if (change <= kSignTol) { converged = true; break; }
  }
  *iterations = it;
  if (!converged) {
    return HasNearImaginaryEigenvalue(H0) ? CareStatus::kNotStabilising
                                          : CareStatus::kNoConvergence;
  }
  typename T::Mat2NxN lhs(2 * n, n), rhs(2 * n, n);
  lhs.topRows(n) = H.topRightCorner(n, n);
  lhs.bottomRows(n) = H.bottomRightCorner(n, n);
  lhs.bottomRows(n).diagonal().array() += 1.0;
  rhs.topRows(n) = -H.topLeftCorner(n, n);
  rhs.topRows(n).diagonal().array() -= 1.0;
  rhs.bottomRows(n) = -H.bottomLeftCorner(n, n);
  Eigen::ColPivHouseholderQR<typename T::Mat2NxN> qr(lhs);
  qr.setThreshold(1e3 * n * kEps);
  if (qr.rank() < n) return CareStatus::kNotStabilising;  // stable subspace not a graph
  typename T::MatN X = qr.solve(rhs);
  *P = gamma * 0.5 * (X + X.transpose());
  return P->allFinite() ? CareStatus::kOk : CareStatus::kNotStabilising;
}

template <int N, int M>
Outcome<N, M> FailedOutcome(int n, int m, CareStatus status) {
  Outcome<N, M> out;
  out.P = Types<N, M>::MatN::Constant(n, n, kNaN);
  out.K = Types<N, M>::MatMN::Constant(m, n, kNaN);
  out.status = status;
  return out;
}

// Rejected answers are NaN-filled so they cannot be used by mistake.
template <int N, int M>
void PoisonUnlessOk(Outcome<N, M>* out) {
  if (out->status == CareStatus::kOk) return;
  out->P.setConstant(kNaN);
  out->K.setConstant(kNaN);
}

template <int N, int M>
Outcome<N, M> ColdSolve(const Problem<N, M>& p, const CareOptions& options,
                        LyapunovSolver<N>* lyapunov) {
  const int n = p.n();
  const int m = static_cast<int>(p.B.cols());
  Iterate<N, M> x = MakeIterate(p);
  int sign_iterations = 0;
  const CareStatus sign = SignFunctionSolve(p, options, &x.P, &sign_iterations);
  if (sign != CareStatus::kOk) {
    Outcome<N, M> out = FailedOutcome<N, M>(n, m, sign);
    out.iterations = sign_iterations;
    return out;
  }
  Evaluate(p, &x);
  const NewtonReport newton = Newton(p, options, &x, lyapunov);
  Outcome<N, M> out;
  Accept(p, options, x, &out);
  out.iterations = sign_iterations + newton.iterations;
  PoisonUnlessOk(&out);
  return out;
}

// Warm start: Newton–Kleinman from P0 when P0 stabilises, else the cold path. With
// Q ≻ 0 the check is the Kleinman gate inside Newton; otherwise it is done up front
// (Lyapunov certificate, eigenvalues when that is inconclusive). The previous solve's
// operator (may be null) is only tried behind the gate: when the chord step it gave
// leads to a start the gate rejects, Newton is rerun from P0 itself.
template <int N, int M, class DP>
Outcome<N, M> WarmSolve(const Problem<N, M>& p, const DP& P0, const CareOptions& options,
                        LyapunovSolver<N>* lyapunov,
                        const LyapunovSolver<N>* previous = nullptr) {
  int spent = 0;
  if (Finite(P0)) {
    Iterate<N, M> x = MakeIterate(p);
    const auto start = [&] {
      x.P = 0.5 * (P0 + P0.transpose());
      Evaluate(p, &x);
    };
    start();
    double max_real = 0;
    bool is_bound = false;
    const bool gate = p.q_positive_definite;
    if (gate || ClosedLoopStable(p, options, x.P, x.K, x.Acl, 0.0, &max_real, &is_bound)) {
      NewtonReport newton = Newton(p, options, &x, lyapunov, gate ? previous : nullptr, gate);
      if (newton.gate_failed && newton.used_previous) {
        spent = newton.iterations;
        start();
        newton = Newton(p, options, &x, lyapunov, static_cast<const LyapunovSolver<N>*>(nullptr),
                        gate);
      }
      spent += newton.iterations;
      if (newton.converged) {
        Outcome<N, M> out;
        Accept(p, options, x, &out);
        out.iterations = spent;
        out.used_warm_start = true;
        if (out.status == CareStatus::kOk) return out;
      }
    }
  }
  Outcome<N, M> out = ColdSolve(p, options, lyapunov);
  out.iterations += spent;
  return out;
}

// The stateless entry points: the Newton operator lives on the stack.
template <int N, int M>
Outcome<N, M> ColdSolve(const Problem<N, M>& p, const CareOptions& options) {
  LyapunovSolver<N> lyapunov(p.n(), ZeroRows(p.B));
  return ColdSolve(p, options, &lyapunov);
}

template <int N, int M, class DP>
Outcome<N, M> WarmSolve(const Problem<N, M>& p, const DP& P0, const CareOptions& options) {
  LyapunovSolver<N> lyapunov(p.n(), ZeroRows(p.B));
  return WarmSolve(p, P0, options, &lyapunov);
}

// --- Result conversion --------------------------------------------------------------

template <class Result, int N, int M>
Result ToResult(const Outcome<N, M>& o) {
  Result r;
  r.P = o.P;
  r.K = o.K;
  r.status = o.status;
  r.relative_residual = o.relative_residual;
  r.max_closed_loop_real = o.max_closed_loop_real;
  r.iterations = o.iterations;
  r.used_warm_start = o.used_warm_start;
  r.closed_loop_real_is_bound = o.closed_loop_real_is_bound;
  return r;
}

CareResult InvalidDynamic(Eigen::Index n, Eigen::Index m, bool sized) {
  CareResult r;
  r.status = CareStatus::kInvalidInput;
  if (sized) {
    r.P = Eigen::MatrixXd::Constant(n, n, kNaN);
    r.K = Eigen::MatrixXd::Constant(m, n, kNaN);
  }
  return r;
}

bool ConsistentSizes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows(), m = B.cols();
  return n >= 1 && m >= 1 && A.cols() == n && B.rows() == n && Q.rows() == n &&
         Q.cols() == n && R.rows() == m && R.cols() == m;
}

using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat52 = Eigen::Matrix<double, 5, 2>;
using Mat2 = Eigen::Matrix<double, 2, 2>;

// Dispatches a dynamic-size call to the fixed 5×2 code or the dynamic instantiation.
template <class Solve5, class SolveX>
CareResult Dispatch(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, Solve5 solve5,
                    SolveX solvex) {
  if (A.rows() == 5 && B.cols() == 2) return ToResult<CareResult>(solve5());
  return ToResult<CareResult>(solvex());
}

// Builds the N×M problem and hands it to `solve`; invalid input never reaches a solver.
template <int N, int M, class DA, class DB, class DQ, class DR, class Solve>
Outcome<N, M> BuildAndSolve(const DA& A, const DB& B, const DQ& Q, const DR& R,
                            const CareOptions& options, Solve solve) {
  Problem<N, M> p;
  if (!BuildProblem(A, B, Q, R, options, &p)) {
    return FailedOutcome<N, M>(static_cast<int>(B.rows()), static_cast<int>(B.cols()),
                               CareStatus::kInvalidInput);
  }
  return solve(p);
}

}  // namespace

std::string_view ToString(CareStatus status) {
  switch (status) {
    case CareStatus::kOk: return "ok";
    case CareStatus::kInvalidInput: return "invalid_input";
    case CareStatus::kNotStabilising: return "not_stabilising";
    case CareStatus::kResidualTooLarge: return "residual_too_large";
    case CareStatus::kNoConvergence: return "no_convergence";
  }
  return "unknown";
}

CareResult5x2 SolveCare5x2(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R,
                           const CareOptions& options) {
  return ToResult<CareResult5x2>(BuildAndSolve<5, 2>(
      A, B, Q, R, options, [&](const auto& p) { return ColdSolve(p, options); }));
}

CareResult5x2 SolveCareWarm5x2(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R,
                               const Mat5& P0, const CareOptions& options) {
  return ToResult<CareResult5x2>(BuildAndSolve<5, 2>(
      A, B, Q, R, options, [&](const auto& p) { return WarmSolve(p, P0, options); }));
}

CareResult5x2 SolveCareWarm5x2(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R,
                               const CareWarmStart5x2& start, CareWarmStart5x2* next,
                               const CareOptions& options) {
  if (next == nullptr || next == &start) {
    throw std::invalid_argument(std::string("SolveCareWarm5x2: next must be a warm start other "
                                            "than start (got ") +
                                (next == nullptr ? "null" : "&start") + ")");
  }
  // A LyapunovSolver<5> is trivially copyable (its layout pointer refers to a per-process
  // table), so the warm start's byte copy copies it.
  using Access = detail::WarmStartAccess<LyapunovSolver<5>>;
  const LyapunovSolver<5>* previous = Access::Get(start);
  LyapunovSolver<5>* op = nullptr;
  const Outcome<5, 2> out = BuildAndSolve<5, 2>(A, B, Q, R, options, [&](const auto& p) {
    op = Access::Make(next, ZeroRows(p.B));
    return start.has_p() ? WarmSolve(p, start.P(), options, op, previous)
                         : ColdSolve(p, options, op);
  });
  if (out.status == CareStatus::kOk) {
    Access::Keep(next, out.P, op, previous);
  } else {
    *next = start;
  }
  return ToResult<CareResult5x2>(out);
}

CareResult SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const CareOptions& options) {
  if (!ConsistentSizes(A, B, Q, R)) return InvalidDynamic(0, 0, false);
  constexpr int X = Eigen::Dynamic;
  const auto cold = [&](const auto& p) { return ColdSolve(p, options); };
  return Dispatch(
      A, B, [&] { return BuildAndSolve<5, 2>(A, B, Q, R, options, cold); },
      [&] { return BuildAndSolve<X, X>(A, B, Q, R, options, cold); });
}

CareResult SolveCareWarm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                         const Eigen::MatrixXd& P0, const CareOptions& options) {
  if (!ConsistentSizes(A, B, Q, R)) return InvalidDynamic(0, 0, false);
  const Eigen::Index n = A.rows(), m = B.cols();
  if (P0.rows() != n || P0.cols() != n) return InvalidDynamic(n, m, true);
  constexpr int X = Eigen::Dynamic;
  return Dispatch(
      A, B,
      [&] {
        return BuildAndSolve<5, 2>(A, B, Q, R, options,
                                   [&](const auto& p) { return WarmSolve(p, Mat5(P0), options); });
      },
      [&] {
        return BuildAndSolve<X, X>(A, B, Q, R, options,
                                   [&](const auto& p) { return WarmSolve(p, P0, options); });
      });
}

double CareRelativeResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P) {
  if (!ConsistentSizes(A, B, Q, R) || P.rows() != A.rows() || P.cols() != A.rows())
    return kNaN;
  const Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) return kNaN;
  // PGP = (L⁻¹BᵀPᵀ)ᵀ(L⁻¹BᵀP) with R = LLᵀ: same quantity as P·G·P, but without the
  // cancellation of the explicit product (see Evaluate), so that the residual of an
  // accurate P is not swamped by the evaluation's own rounding.
  const Eigen::MatrixXd Y1 = llt.matrixL().solve(B.transpose() * P.transpose());
  const Eigen::MatrixXd Y2 = llt.matrixL().solve(B.transpose() * P);
  const Eigen::MatrixXd AtP = A.transpose() * P;
  const Eigen::MatrixXd PA = P * A;
  const Eigen::MatrixXd PGP = Y1.transpose() * Y2;
  const double num = (AtP + PA - PGP + Q).norm();
  const double den = AtP.norm() + PA.norm() + PGP.norm() + Q.norm();
  if (den > 0) return num / den;
  return num == 0 ? 0.0 : kInf;
}

}  // namespace testbed::math
