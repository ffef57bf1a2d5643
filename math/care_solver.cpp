// CARE solver: matrix-sign cold path, Newton–Kleinman warm path and the acceptance
// checks shared by both. Everything is a template on the sizes (N, M) so that the
// SDRE case n = 5, m = 2 runs on fixed-size Eigen types without heap allocation; the
// same code instantiated with Eigen::Dynamic serves every other size.
#include "math/care_solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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

template <class Mat>
bool PositiveDefinite(const Mat& S) {
  Mat L(S.rows(), S.cols());
  return Cholesky(S, &L);
}

// ‖L⁻¹‖_F² for a lower-triangular L with positive diagonal (column-wise substitution).
template <class Mat>
double InverseSquaredNorm(const Mat& L) {
  const int n = static_cast<int>(L.rows());
  const Eigen::Matrix<double, Mat::RowsAtCompileTime, 1> inv = L.diagonal().cwiseInverse();
  double total = 0;
  for (int c = 0; c < n; ++c) {  // column c of L⁻¹, entries c..n−1
    Eigen::Matrix<double, Mat::RowsAtCompileTime, 1> y(n);
    for (int i = c; i < n; ++i) {
      double t = i == c ? 1.0 : 0.0;
      for (int k = c; k < i; ++k) t -= L(i, k) * y(k);
      y(i) = t * inv(i);
      total += y(i) * y(i);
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

// Q ⪰ 0 up to kPsdTol: exact for diagonal Q, a shifted Cholesky otherwise. Also tells
// whether Q ≻ 0 (diagonal: all entries positive; else an unshifted Cholesky succeeds).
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

// Two doubles that the compiler keeps in one SSE register. Every access to the
// elimination array goes through whole, 16-byte aligned pairs: mixing 8- and 16-byte
// stores and loads on the same data defeats store-to-load forwarding, which made a
// plain scalar version of the kernel below about 1.5× slower.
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

// Per-row scratch of the elimination: a std::array for fixed sizes, a vector otherwise.
template <int VS, class T>
using RowArray = std::conditional_t<VS == Eigen::Dynamic, std::vector<T>,
                                    std::array<T, (VS == Eigen::Dynamic ? 1 : VS)>>;

// Index of the unknown X(i, j) = X(j, i) in the packed upper triangle (row by row).
constexpr int VechIndex(int i, int j, int n) {
  if (i > j) std::swap(i, j);
  return i * n - i * (i - 1) / 2 + (j - i);
}

// Solver for the Lyapunov equation MᵀX + XM = C on symmetric X, as the n(n+1)/2 linear
// system of its symmetric Kronecker form. For n ≤ 12 this is cheaper than Bartels–Stewart
// (no Schur decomposition): for n = 5 it is one 15×15 elimination. Fixed n: all storage
// on the stack.
template <int N>
class LyapunovSolver {
 public:
  static constexpr int kV = Vech(N);
  using MatN = Eigen::Matrix<double, N, N>;

  explicit LyapunovSolver(int n)
      : n_(n), v_(n * (n + 1) / 2), pairs_((v_ + 2) / 2), index_(n, n) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) index_(i, j) = VechIndex(i, j, n);
    if constexpr (kV == Eigen::Dynamic) {
      data_.resize(static_cast<size_t>(v_) * pairs_);
      rows_.resize(v_);
    }
  }

  // False when the operator is singular to working precision (M has eigenvalues with
  // λᵢ + λⱼ ≈ 0) or the data are not finite.
  bool Solve(const MatN& Mcl, const MatN& C, MatN* X) {
    Assemble(Mcl, C);
    Eigen::Matrix<double, kV, 1> x(v_);
    // Every coefficient is a sum of at most two entries of M.
    if (!Eliminate(2.0 * Mcl.cwiseAbs().maxCoeff(), x.data())) return false;
    for (int i = 0; i < n_; ++i)
      for (int j = i; j < n_; ++j) (*X)(i, j) = (*X)(j, i) = x(index_(i, j));
    return true;
  }

 private:
  double Get(int r, int c) const { return rows_[r][c >> 1][c & 1]; }

  // Row (k, l): (MᵀX + XM)(k, l) = Σ_q M(q,k) X(q,l) + Σ_q X(k,q) M(q,l) = C(k, l); the
  // right-hand side is column v.
  void Assemble(const MatN& Mcl, const MatN& C) {
    std::fill(data_.begin(), data_.end(), Splat(0.0));
    for (int r = 0; r < v_; ++r) rows_[r] = data_.data() + static_cast<size_t>(r) * pairs_;
    const auto add = [this](int r, int c, double value) { rows_[r][c >> 1][c & 1] += value; };
    for (int k = 0; k < n_; ++k) {
      for (int l = k; l < n_; ++l) {
        const int row = index_(k, l);
        for (int q = 0; q < n_; ++q) {
          add(row, index_(q, l), Mcl(q, k));
          add(row, index_(k, q), Mcl(q, l));
        }
        add(row, v_, C(k, l));
      }
    }
  }

  // Gaussian elimination with partial pivoting on the augmented rows, then back
  // substitution into x. Rows are swapped through pointers, the next column's pivot is
  // searched while that column is updated, zero multipliers are skipped (the Kronecker
  // matrix starts sparse), and back substitution runs column-wise so that its updates are
  // independent (a row-wise dot product would be one long chain of dependent subtractions).
  bool Eliminate(double scale, double* x) {
    const int v = v_, w = pairs_;
    if (!(scale > 0) || !std::isfinite(scale)) return false;
    const double tiny = v * kEps * scale;
    RowArray<kV, double> inverse_pivot{};
    if constexpr (kV == Eigen::Dynamic) inverse_pivot.resize(v);
    int piv = 0;
    double best = -1;
    for (int r = 0; r < v; ++r) {
      const double m = std::abs(Get(r, 0));
      if (m > best) { best = m; piv = r; }
    }
    for (int c = 0; c < v; ++c) {
      if (!(best > tiny)) return false;
      std::swap(rows_[c], rows_[piv]);
      const Pair* pivot_row = rows_[c];
      const double inv = 1.0 / Get(c, c);
      inverse_pivot[c] = inv;
      const int j0 = c >> 1;  // pair holding column c; updating its other half is harmless
      const int next = c + 1 < v ? c + 1 : c;
      piv = c + 1;
      best = -1;
      for (int r = c + 1; r < v; ++r) {
        Pair* row = rows_[r];
        const double f = row[j0][c & 1] * inv;
        if (f != 0.0) {
          const Pair fp = Splat(f);
          for (int j = j0; j < w; ++j) row[j] -= fp * pivot_row[j];
        }
        const double m = std::abs(row[next >> 1][next & 1]);
        if (m > best) { best = m; piv = r; }
      }
    }
    for (int r = 0; r < v; ++r) x[r] = Get(r, v);
    for (int c = v - 1; c >= 0; --c) {
      x[c] *= inverse_pivot[c];
      const double xc = x[c];
      for (int r = 0; r < c; ++r) x[r] -= Get(r, c) * xc;
    }
    for (int r = 0; r < v; ++r)
      if (!std::isfinite(x[r])) return false;
    return true;
  }

  int n_, v_, pairs_;
  Eigen::Matrix<int, N, N> index_;
  std::conditional_t<kV == Eigen::Dynamic, std::vector<Pair>,
                     std::array<Pair, (kV == Eigen::Dynamic ? 1 : kV * ((kV + 2) / 2))>>
      data_;  // filled by Assemble
  RowArray<kV, Pair*> rows_{};
};

// Rigorous sufficient test that A − BK is Hurwitz with max Re λ ≤ −μ: P ≻ 0 and
// W = −(Acl + μI)ᵀP − P(Acl + μI) ≻ 0 (Lyapunov). Rounding is accounted for by shifting
// both matrices by bounds on (a) the error of the computed Acl, (b) the error of the
// computed products, (c) the backward error of Cholesky (|ΔW| ≤ γ_{n+1}|Rᵀ||R|, whose
// norm is at most γ_{n+1}·trace W). On success *bound receives a certified upper bound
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
  MatN chol(n, n);
  if (!Cholesky(shifted, &chol)) return false;

  MatN L(n, n);
  L.noalias() = Acl.transpose() * P;
  MatN W = -(L + L.transpose()) - (2.0 * mu) * P;
  const double norm_p = P.norm();
  const double acl_err = (m + 2) * kEps * (p.norm_a + p.norm_b * K.norm());
  const double delta = gamma * (2.0 * Acl.norm() * norm_p + 2.0 * mu * norm_p +
                                std::abs(W.trace())) +
                       2.0 * acl_err * norm_p;
  W.diagonal().array() -= delta;
  if (!Cholesky(W, &chol)) return false;
  const double sigma2 = 1.0 / InverseSquaredNorm(chol);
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

struct NewtonReport {
  bool converged = false;
  bool gate_failed = false;  // Kleinman gate (see Newton) rejected the start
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

// Newton's method on F(P) = 0 in correction form: (A−BK)ᵀΔ + Δ(A−BK) = −F(P), then
// P ← P + tΔ. This is Newton–Kleinman written so that each step solves for the
// correction, which keeps the accuracy set by the residual. t = 1 (plain Newton) unless
// the full step fails to halve the residual; then t comes from an exact line search on
// F(P + tΔ) = F + tL(Δ) − t²ΔGΔ (Benner–Byers), which keeps the residual decreasing in
// the slow phase of ill-conditioned problems. (Chord steps, reusing the factored operator
// once the steps are small, were tried and dropped: on the SDRE problems they contract
// only ~100× per step, no cheaper than Newton per digit gained.)
// *x must be evaluated on entry; it is the best iterate on exit.
// kleinman_gate (needs Q ≻ 0): stop unless the first full step P₁ = P₀ + Δ₀ is positive
// definite. P₁ solves (A−BK₀)ᵀP₁ + P₁(A−BK₀) = −(Q + K₀ᵀRK₀), so by Lyapunov's theorem
// P₁ ≻ 0 exactly when A − BK₀ is Hurwitz, i.e. when the start stabilises: the check
// Kleinman's convergence theorem needs, for the price of one Cholesky. (It only decides
// whether to continue; the answer itself is certified separately.)
template <int N, int M>
NewtonReport Newton(const Problem<N, M>& p, const CareOptions& options, Iterate<N, M>* x,
                    bool kleinman_gate = false) {
  using T = Types<N, M>;
  const int n = p.n();
  const double tol = options.residual_tolerance;
  const double target = tol * kNewtonTargetFraction;
  typename T::MatN D(n, n);
  Iterate<N, M> other = *x;
  Iterate<N, M>* cur = x;
  Iterate<N, M>* trial = &other;
  LyapunovSolver<N> lyapunov(n);
  NewtonReport rep;
  for (int it = 0;; ++it) {
    rep.iterations = it;
    rep.residual = cur->residual;
    if (!std::isfinite(cur->residual)) break;
    if (cur->residual <= target) {
      rep.converged = true;
      break;
    }
    if (it >= options.max_newton_iterations) break;
    if (!lyapunov.Solve(cur->Acl, -cur->F, &D)) break;
    trial->P = cur->P + D;  // exactly symmetric: both terms are
    if (kleinman_gate && it == 0 && !PositiveDefinite(trial->P)) {
      rep.gate_failed = true;
      break;
    }
    Evaluate(p, trial);
    if (!(trial->residual <= 0.5 * cur->residual)) {
      const double t = LineSearchStep(p, *cur, D);
      if (t == 0.0) break;  // no decrease along Δ: stalled at rounding level
      trial->P = cur->P + t * D;
      Evaluate(p, trial);
      if (!(trial->residual < cur->residual)) break;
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
Iterate<N, M> MakeIterate(const Problem<N, M>& p) {
  const int n = p.n(), m = static_cast<int>(p.B.cols());
  Iterate<N, M> x;
  x.P.resize(n, n);
  x.F.resize(n, n);
  x.Acl.resize(n, n);
  x.K.resize(m, n);
  return x;
}

template <int N, int M>
Outcome<N, M> ColdSolve(const Problem<N, M>& p, const CareOptions& options) {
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
  const NewtonReport newton = Newton(p, options, &x);
  Outcome<N, M> out;
  Accept(p, options, x, &out);
  out.iterations = sign_iterations + newton.iterations;
  PoisonUnlessOk(&out);
  return out;
}

// Warm start: Newton–Kleinman from P0 when P0 stabilises, else the cold path. With
// Q ≻ 0 the check is the Kleinman gate inside Newton; otherwise it is done up front
// (Lyapunov certificate, eigenvalues when that is inconclusive).
template <int N, int M, class DP>
Outcome<N, M> WarmSolve(const Problem<N, M>& p, const DP& P0, const CareOptions& options) {
  int spent = 0;
  if (Finite(P0)) {
    Iterate<N, M> x = MakeIterate(p);
    x.P = 0.5 * (P0 + P0.transpose());
    Evaluate(p, &x);
    double max_real = 0;
    bool is_bound = false;
    const bool gate = p.q_positive_definite;
    if (gate || ClosedLoopStable(p, options, x.P, x.K, x.Acl, 0.0, &max_real, &is_bound)) {
      const NewtonReport newton = Newton(p, options, &x, gate);
      spent = newton.iterations;
      if (newton.converged) {
        Outcome<N, M> out;
        Accept(p, options, x, &out);
        out.iterations = spent;
        out.used_warm_start = true;
        if (out.status == CareStatus::kOk) return out;
      }
    }
  }
  Outcome<N, M> out = ColdSolve(p, options);
  out.iterations += spent;
  return out;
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
