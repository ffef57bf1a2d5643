// NewtonRefine: Newton steps, chord steps with the last factored operator, and the exact
// line search that keeps the residual decreasing on ill-conditioned problems.
#include "math/care_newton.h"

#include <cmath>
#include <utility>

#include "math/dense_kernels.h"

namespace testbed::math {
namespace {

constexpr int X = Eigen::Dynamic;
// Newton stops early at this fraction of the acceptance tolerance; when rounding stalls
// it above that, any residual within the tolerance is accepted.
constexpr double kNewtonTargetFraction = 1e-2;
// A chord step is taken when its predicted residual r²/r₋ (see NewtonRefine) is below
// this multiple of the target. On the SDRE trajectory the actual residual is 1-15× the
// prediction; 1e-2, 0.1, 0.3 and 1 were compared by full-step counts (1 fewest).
constexpr double kChordMargin = 1.0;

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
double LineSearchStep(const CareProblem<N, M>& p, const CareIterate<N, M>& x,
                      const typename CareTypes<N, M>::MatN& D) {
  using T = CareTypes<N, M>;
  const int n = p.n();
  typename T::MatN V(n, n), W(n, n);
  V.noalias() = x.Acl.transpose() * D;
  V = (V + V.transpose()).eval();
  typename T::MatMN Z;  // ΔGΔ = ZᵀZ, Z = L⁻¹BᵀΔ (see EvaluateIterate)
  Z.noalias() = p.l_inv_bt * D;
  W.noalias() = Z.transpose() * Z;
  return ExactLineSearch(x.F.squaredNorm(), x.F.cwiseProduct(V).sum(), V.squaredNorm(),
                         x.F.cwiseProduct(W).sum(), V.cwiseProduct(W).sum(), W.squaredNorm());
}

}  // namespace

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
// ~100× per step on the SDRE problems, no cheaper per digit than Newton, and are not
// taken (docs/performance.md).
// The Kleinman gate: P₁ = P₀ + Δ₀ solves (A−BK₀)ᵀP₁ + P₁(A−BK₀) = −(Q + K₀ᵀRK₀), so by
// Lyapunov's theorem P₁ ≻ 0 exactly when A − BK₀ is Hurwitz, i.e. when the start
// stabilises: the check Kleinman's convergence theorem needs, for the price of one LDLᵀ.
// (It only decides whether to continue; the answer itself is certified separately.)
// The previous operator's chord step takes the residual down ~5× (median) on the SDRE
// trajectory for the price of a back substitution, which is often what lets one full step
// and a chord finish instead of two full steps.
template <int N, int M>
NewtonReport NewtonRefine(const CareProblem<N, M>& p, const CareOptions& options,
                          CareIterate<N, M>* x, LyapunovSolver<N>* lyapunov,
                          const LyapunovSolver<N>* previous, bool kleinman_gate) {
  using T = CareTypes<N, M>;
  const int n = p.n();
  const double tol = options.residual_tolerance;
  const double target = tol * kNewtonTargetFraction;
  typename T::MatN D(n, n);
  CareIterate<N, M> other = MakeIterate(p);  // written before read
  CareIterate<N, M>* cur = x;
  CareIterate<N, M>* trial = &other;
  NewtonReport rep;
  int it = 0;
  if (previous != nullptr && previous->SameShape(*lyapunov) && cur->residual > target &&
      std::isfinite(cur->residual) && previous->SolveAgain(-cur->F, &D)) {
    it = 1;
    trial->P = cur->P + D;
    EvaluateIterate(p, trial);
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
      EvaluateIterate(p, trial);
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
    EvaluateIterate(p, trial);
    before_last_step = r;
    if (!(trial->residual <= 0.5 * r)) {
      before_last_step = 0;
      const double t = LineSearchStep(p, *cur, D);
      if (t == 0.0) break;  // no decrease along Δ: stalled at rounding level
      trial->P = cur->P + t * D;
      EvaluateIterate(p, trial);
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

template NewtonReport NewtonRefine(const CareProblem<5, 2>&, const CareOptions&,
                                   CareIterate<5, 2>*, LyapunovSolver<5>*,
                                   const LyapunovSolver<5>*, bool);
template NewtonReport NewtonRefine(const CareProblem<X, X>&, const CareOptions&,
                                   CareIterate<X, X>*, LyapunovSolver<X>*,
                                   const LyapunovSolver<X>*, bool);

}  // namespace testbed::math
