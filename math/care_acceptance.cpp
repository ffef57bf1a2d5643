// The acceptance checks: Lyapunov certificate, eigenvalue fallback, final verdict.
#include "math/care_acceptance.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "math/dense_kernels.h"

namespace testbed::math {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int X = Eigen::Dynamic;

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
bool LyapunovCertificate(const CareProblem<N, M>& p, const typename CareTypes<N, M>::MatN& P,
                         const typename CareTypes<N, M>::MatMN& K,
                         const typename CareTypes<N, M>::MatN& Acl, double mu, double* bound) {
  using MatN = typename CareTypes<N, M>::MatN;
  const int n = p.n();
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
  const double acl_err = (p.m() + 2) * kEps * (p.norm_a + p.norm_b * K.norm());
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
  if (!Finite(Acl)) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::EigenSolver<MatN> es(Acl, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return es.eigenvalues().real().maxCoeff();
}

}  // namespace

template <int N, int M>
bool ClosedLoopStable(const CareProblem<N, M>& p, const CareOptions& options,
                      const typename CareTypes<N, M>::MatN& P,
                      const typename CareTypes<N, M>::MatMN& K,
                      const typename CareTypes<N, M>::MatN& Acl, double mu, double* max_real,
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

template <int N, int M>
void AcceptCandidate(const CareProblem<N, M>& p, const CareOptions& options,
                     const CareIterate<N, M>& x, CareOutcome<N, M>* out) {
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

template bool ClosedLoopStable(const CareProblem<5, 2>&, const CareOptions&,
                               const CareTypes<5, 2>::MatN&, const CareTypes<5, 2>::MatMN&,
                               const CareTypes<5, 2>::MatN&, double, double*, bool*);
template bool ClosedLoopStable(const CareProblem<X, X>&, const CareOptions&,
                               const CareTypes<X, X>::MatN&, const CareTypes<X, X>::MatMN&,
                               const CareTypes<X, X>::MatN&, double, double*, bool*);
template void AcceptCandidate(const CareProblem<5, 2>&, const CareOptions&,
                              const CareIterate<5, 2>&, CareOutcome<5, 2>*);
template void AcceptCandidate(const CareProblem<X, X>&, const CareOptions&,
                              const CareIterate<X, X>&, CareOutcome<X, X>*);

}  // namespace testbed::math
