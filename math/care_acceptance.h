// When the Riccati solver accepts a candidate P: finite, symmetric, residual within the
// tolerance, and A − BK Hurwitz with the margin μ, shown by a rounding-aware Lyapunov
// certificate or, when that is inconclusive (or asked for), by the eigenvalues.
#pragma once

#include "math/care_options.h"
#include "math/care_problem.h"

namespace testbed::math {

// Closed loop Hurwitz with max Re λ(Acl) ≤ −mu (1/s): certificate first (unless
// options.compute_closed_loop_eigenvalues), eigenvalues when it is inconclusive.
// *max_real receives max Re λ, or its certified bound (then *is_bound is true).
template <int N, int M>
bool ClosedLoopStable(const CareProblem<N, M>& p, const CareOptions& options,
                      const typename CareTypes<N, M>::MatN& P,
                      const typename CareTypes<N, M>::MatMN& K,
                      const typename CareTypes<N, M>::MatN& Acl, double mu, double* max_real,
                      bool* is_bound);

// The final verdict on x (evaluated): fills *out's P, K, residual, status and the
// closed-loop report. Does not poison a rejected answer (PoisonUnlessOk does).
template <int N, int M>
void AcceptCandidate(const CareProblem<N, M>& p, const CareOptions& options,
                     const CareIterate<N, M>& x, CareOutcome<N, M>* out);

// Defined for (5, 2) and (Eigen::Dynamic, Eigen::Dynamic) only.

}  // namespace testbed::math
