// SignFunctionSolve: the scaled sign iteration, its Hamiltonian projection and the
// least-squares read-out of P from the stable subspace.
#include "math/care_sign_function.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>

namespace testbed::math {
namespace {

constexpr int X = Eigen::Dynamic;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// The iteration stops once an update changes H by less than this (relative, 1-norm).
// Convergence is quadratic there, so the last iterate is accurate to about its square.
constexpr double kSignTol = 1e-7;
// Below this relative change the determinant scaling is switched off: it only slows the
// final, quadratically convergent phase.
constexpr double kSignScalingOff = 1e-2;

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

}  // namespace

// Stable invariant subspace of H = [A, −G; −Q, −Aᵀ] from its matrix sign, by Newton's
// iteration H ← (H/c + c H⁻¹)/2 with determinant scaling c = |det H|^{1/2n}. The equation
// is first rescaled (P = γ P̃) so that the blocks γG and Q/γ have equal norms. With
// S = sign(H), (S + I)[I; P̃] = 0, i.e. [S12; S22 + I] P̃ = −[S11 + I; S21], solved in the
// least-squares sense (it is consistent, 2n×n, full rank iff the stable subspace is a
// graph).
template <int N, int M>
CareStatus SignFunctionSolve(const CareProblem<N, M>& p, const CareOptions& options,
                             typename CareTypes<N, M>::MatN* P, int* iterations) {
  using T = CareTypes<N, M>;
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
  typename T::MatN Xs = qr.solve(rhs);
  *P = gamma * 0.5 * (Xs + Xs.transpose());
  return P->allFinite() ? CareStatus::kOk : CareStatus::kNotStabilising;
}

template CareStatus SignFunctionSolve(const CareProblem<5, 2>&, const CareOptions&,
                                      CareTypes<5, 2>::MatN*, int*);
template CareStatus SignFunctionSolve(const CareProblem<X, X>&, const CareOptions&,
                                      CareTypes<X, X>::MatN*, int*);

}  // namespace testbed::math
