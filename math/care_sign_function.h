// The cold path's start: the stabilising solution from the matrix sign function of the
// Hamiltonian [A, −G; −Q, −Aᵀ] (Newton's iteration with determinant scaling), accurate to
// about the square of its stopping tolerance; NewtonRefine restores full accuracy.
#pragma once

#include "math/care_options.h"
#include "math/care_problem.h"

namespace testbed::math {

// *P (symmetric) on kOk; kNotStabilising when the Hamiltonian has eigenvalues on or next
// to the imaginary axis or its stable subspace is not a graph; kNoConvergence when the
// iteration budget (options.max_sign_iterations) runs out. *iterations: sign steps taken.
// Defined for (5, 2) and (Eigen::Dynamic, Eigen::Dynamic).
template <int N, int M>
CareStatus SignFunctionSolve(const CareProblem<N, M>& p, const CareOptions& options,
                             typename CareTypes<N, M>::MatN* P, int* iterations);

}  // namespace testbed::math
