// LyapunovSolver: the layout of the Kronecker system, the prepared elimination of the
// fixed columns, the per-solve elimination of the free ones and back substitution.
#include "math/lyapunov_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "math/dense_kernels.h"

namespace testbed::math {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Index of the unknown X(i, j) = X(j, i) in the packed upper triangle (row by row).
constexpr int VechIndex(int i, int j, int n) {
  if (i > j) std::swap(i, j);
  return i * n - i * (i - 1) / 2 + (j - i);
}

}  // namespace

template <int N>
void LyapunovSolver<N>::Reset(int n, const RowMask& fixed) {
  if constexpr (N == Eigen::Dynamic) {
    own_layout_ = MakeLayout(n, fixed);
  } else {
    layout_ = &CachedLayout(fixed);
  }
  prepared_ = false;
  factored_ = false;
  const Layout& s = layout();
  Resize(&fixed_, static_cast<size_t>(s.v) * static_cast<size_t>(std::max(s.nz, 1)));
  Resize(&free_, static_cast<size_t>(s.v) * static_cast<size_t>(s.free_pairs));
  Resize(&base_, static_cast<size_t>(s.v) * static_cast<size_t>(s.free_pairs));
  Resize(&perm_, static_cast<size_t>(s.v));
  Resize(&prepared_perm_, static_cast<size_t>(s.v));
  Resize(&inverse_pivot_, static_cast<size_t>(s.v));
  Resize(&replay_, static_cast<size_t>(s.v) * static_cast<size_t>(std::max(s.nz, 1)));
  Resize(&free_replay_, static_cast<size_t>(s.v) * static_cast<size_t>(s.v));
}

template <int N>
const typename LyapunovSolver<N>::Layout& LyapunovSolver<N>::layout() const {
  if constexpr (N == Eigen::Dynamic) {
    return own_layout_;
  } else {
    return *layout_;
  }
}

template <int N>
bool LyapunovSolver<N>::IsSdreShape() const {
  if constexpr (N != 5) return false;
  return layout_->nz == kSdreNz;
}

template <int N>
bool LyapunovSolver<N>::Solve(const MatN& M, const MatN& C, MatN* X) {
  if (IsSdreShape()) return SolveShaped<kSdreV, kSdreNz, kSdreFreePairs>(M, C, X);
  return SolveShaped<0, 0, 0>(M, C, X);
}

template <int N>
bool LyapunovSolver<N>::SolveAgain(const MatN& C, MatN* X) const {
  if (!factored_) return false;
  const Layout& s = layout();
  Storage<double, kFixedV> rhs;  // by block (equation), as the rows of free_
  Resize(&rhs, static_cast<size_t>(s.v));
  for (int e = 0; e < s.v; ++e) rhs[e] = C.data()[s.rhs_terms[e].source];  // block e's
  const auto apply = [&](const Multiplier& m) { rhs[m.row] -= m.factor * rhs[m.pivot]; };
  std::for_each(replay_.begin(), replay_.begin() + replay_count_, apply);
  std::for_each(free_replay_.begin(), free_replay_.begin() + free_replay_count_, apply);
  if (IsSdreShape()) return BackSubstitute<kSdreV, kSdreNz, kSdreFreePairs>(rhs.data(), 1, X);
  return BackSubstitute<0, 0, 0>(rhs.data(), 1, X);
}

template <int N>
template <int V, int NZ, int FP>
bool LyapunovSolver<N>::SolveShaped(const MatN& M, const MatN& C, MatN* X) {
  factored_ = false;
  if (!prepared_) Prepare<V, NZ, FP>(M);
  // Every coefficient is a sum of at most two entries of M.
  const double scale = 2.0 * M.cwiseAbs().maxCoeff();
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  const Layout& s = layout();
  const double tiny = s.v * kEps * scale;
  if (!(min_fixed_pivot_ > tiny)) return false;
  Assemble<V, NZ, FP>(M, C);
  if (!EliminateFree<V, NZ, FP>(tiny)) return false;
  factored_ = true;
  // The right-hand side is free_'s column v − nz.
  return BackSubstitute<V, NZ, FP>(FreeDoubles() + (s.v - s.nz), 2 * s.free_pairs, X);
}

// Row (k, l) of the operator: (MᵀX + XM)(k, l) = Σ_q M(q,k) X(q,l) + Σ_q X(k,q) M(q,l).
template <int N>
typename LyapunovSolver<N>::Layout LyapunovSolver<N>::MakeLayout(int n, const RowMask& fixed) {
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
template <int N>
const typename LyapunovSolver<N>::Layout& LyapunovSolver<N>::CachedLayout(const RowMask& fixed) {
  static constexpr int kRows = N == Eigen::Dynamic ? 0 : N;  // dynamic n keeps its own layout
  static const std::array<Layout, (1 << kRows)> layouts = [] {
    std::array<Layout, (1 << kRows)> all;
    for (int bits = 0; bits < (1 << kRows); ++bits) {
      RowMask mask(kRows);
      for (int i = 0; i < kRows; ++i) mask(i) = ((bits >> i) & 1) != 0;
      all[static_cast<size_t>(bits)] = MakeLayout(kRows, mask);
    }
    return all;
  }();
  int bits = 0;
  for (int i = 0; i < kRows; ++i) bits |= fixed(i) ? (1 << i) : 0;
  return layouts[static_cast<size_t>(bits)];
}

// Fills the fixed columns and the free columns' fixed part (base_) from M's fixed rows,
// then eliminates the fixed columns.
template <int N>
template <int V, int NZ, int FP>
void LyapunovSolver<N>::Prepare(const MatN& M) {
  prepared_ = true;
  const Layout& s = layout();
  const int v = V > 0 ? V : s.v, nz = V > 0 ? NZ : s.nz, fp = V > 0 ? FP : s.free_pairs;
  std::fill(fixed_.begin(), fixed_.begin() + v * nz, 0.0);
  std::fill(base_.begin(), base_.begin() + v * fp, Pair{0.0, 0.0});
  const double* m = M.data();
  double* base = reinterpret_cast<double*>(base_.data());
  for (const Term& t : s.fixed_terms) fixed_[t.dest] += m[t.source];
  for (const Term& t : s.base_terms) base[t.dest] += m[t.source];
  EliminateFixed<V, NZ>();
  std::copy(perm_.begin(), perm_.begin() + v, prepared_perm_.begin());
}

// The first nz steps of the elimination, on the fixed columns only. Records the nonzero
// multipliers in step order for the free columns.
template <int N>
template <int V, int NZ>
void LyapunovSolver<N>::EliminateFixed() {
  const Layout& s = layout();
  const int v = V > 0 ? V : s.v, nz = V > 0 ? NZ : s.nz;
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

// This step's free columns: the prepared base plus the terms of M's other rows, C in the
// last column; then the prepared elimination steps applied to them.
template <int N>
template <int V, int NZ, int FP>
void LyapunovSolver<N>::Assemble(const MatN& M, const MatN& C) {
  const Layout& s = layout();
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
    const Pair f = Pair{r.factor, r.factor};
    for (int j = 0; j < fp; ++j) row[j] -= f * pivot_row[j];
  }
}

// The remaining steps with partial pivoting on the free columns, recording the nonzero
// multipliers for SolveAgain. The next column's pivot is searched while that column is
// updated, and zero multipliers are skipped (the Kronecker matrix starts sparse).
template <int N>
template <int V, int NZ, int FP>
bool LyapunovSolver<N>::EliminateFree(double tiny) {
  const Layout& s = layout();
  const int v = V > 0 ? V : s.v, nz = V > 0 ? NZ : s.nz, fp = V > 0 ? FP : s.free_pairs;
  const auto row = [&](int position) { return free_.data() + perm_[position] * fp; };
  int count = 0;
  bool ok = true;
  // The search keeps the pivot's signed value, so that its division starts as soon as the
  // search ends instead of after the row swap and a reload through perm_.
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
        const Pair fpair = Pair{f, f};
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
// product is one long chain of dependent subtractions). The eliminated right-hand side of
// block b is rhs[b · rhs_stride].
template <int N>
template <int V, int NZ, int FP>
bool LyapunovSolver<N>::BackSubstitute(const double* rhs, int rhs_stride, MatN* X) const {
  const Layout& s = layout();
  const int v = V > 0 ? V : s.v, nz = V > 0 ? NZ : s.nz;
  const int stride = 2 * (V > 0 ? FP : s.free_pairs);
  const double* free = FreeDoubles();
  Storage<const double*, kFixedV> free_row, fixed_row;
  Resize(&free_row, static_cast<size_t>(v));
  Resize(&fixed_row, static_cast<size_t>(v));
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

template class LyapunovSolver<5>;
template class LyapunovSolver<Eigen::Dynamic>;

}  // namespace testbed::math
