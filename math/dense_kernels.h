// Small dense kernels of the Riccati solver, for Eigen matrices of any size (fixed or
// dynamic): finiteness and symmetry checks, Cholesky and LDLᵀ factorisations, triangular
// solves. Plain loops: at n ≤ ~12 Eigen's general kernels cost several times more.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace testbed::math {

// All entries finite: x·0 is 0 for finite x and NaN for ±Inf and NaN, and a sum of exact
// zeros is exactly 0 (one pass; Eigen's allFinite makes two).
template <class Derived>
bool Finite(const Eigen::MatrixBase<Derived>& X) {
  return (X.array() * 0.0).sum() == 0.0;
}

// max |X − Xᵀ| ≤ tolerance · max |X| (tolerance dimensionless).
template <class Derived>
bool NearlySymmetric(const Eigen::MatrixBase<Derived>& X, double tolerance) {
  const double scale = X.cwiseAbs().maxCoeff();
  return (X - X.transpose()).cwiseAbs().maxCoeff() <= tolerance * scale;
}

// Cholesky factor S = LLᵀ of a symmetric matrix (Eigen's LLT also estimates a norm and
// dispatches to general kernels, several times slower at n = 5). False unless every
// pivot is positive and finite.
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
// products, with one more rounding in w or the division). The positive-definiteness
// checks use it: it needs no chain of square roots. False unless every pivot is positive
// and finite; L's upper triangle is left unspecified.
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

// Y ← L⁻¹Y and Y ← L⁻ᵀY for a lower-triangular L (m×m, m tiny): Eigen's triangular
// solve dispatches to a general blocked kernel.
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

// Q ⪰ 0 up to a relative negative eigenvalue of `tolerance` (dimensionless): exact for a
// diagonal Q, a shifted LDLᵀ otherwise. Also tells whether Q ≻ 0 (diagonal: all entries
// positive; else an unshifted LDLᵀ succeeds).
template <class MatN>
bool PositiveSemidefinite(const MatN& Q, double tolerance, bool* definite) {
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
  shifted.diagonal().array() += tolerance * Q.norm() + std::numeric_limits<double>::min();
  return PositiveDefinite(shifted);
}

}  // namespace testbed::math
