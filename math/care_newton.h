// Newton's method on the Riccati equation F(P) = 0 (Newton–Kleinman in correction form,
// with exact line search and chord steps): the refinement after the cold path's sign
// function, and the whole of the warm path from the previous step's P.
#pragma once

#include "math/care_options.h"
#include "math/care_problem.h"
#include "math/lyapunov_solver.h"

namespace testbed::math {

struct NewtonReport {
  bool converged = false;
  bool gate_failed = false;    // the Kleinman gate (see NewtonRefine) rejected the start
  bool used_previous = false;  // the previous solve's operator gave the first step
  int iterations = 0;          // Newton and chord steps
  double residual = std::numeric_limits<double>::infinity();  // dimensionless
};

// Refines *x (evaluated on entry; the best iterate on exit). *lyapunov (Reset for this
// problem's B) factors the steps' operators and holds the last one on exit.
// previous (may be null): the factored operator of the previous solve of a sequence; one
// chord step with it comes first, kept only when it lowers the residual.
// kleinman_gate (needs Q ≻ 0): stop unless the first full step is positive definite,
// i.e. unless the start stabilises (see care_newton.cpp).
// Defined for (5, 2) and (Eigen::Dynamic, Eigen::Dynamic).
template <int N, int M>
NewtonReport NewtonRefine(const CareProblem<N, M>& p, const CareOptions& options,
                          CareIterate<N, M>* x, LyapunovSolver<N>* lyapunov,
                          const LyapunovSolver<N>* previous = nullptr,
                          bool kleinman_gate = false);

}  // namespace testbed::math
