// What a Riccati solve reports (CareStatus) and the thresholds by which it accepts an
// answer (CareOptions): plain types, apart from the solver, so that configuration
// headers can hold them without pulling in Eigen/Dense.
#pragma once

#include <string_view>

namespace testbed::math {

enum class CareStatus {
  kOk,                // P is symmetric, residual within tolerance, A − B K Hurwitz.
  kInvalidInput,      // Wrong sizes, non-finite entries, R not positive definite, Q not PSD
                      // (Q, R symmetric to 1e-12 relative; Q ⪰ −1e-12·‖Q‖_F·I), bad options.
  kNotStabilising,    // No stabilising solution (imaginary-axis Hamiltonian eigenvalues,
                      // or the closed loop is not Hurwitz with the required margin).
  kResidualTooLarge,  // An iterate was found but fails the relative-residual check.
  kNoConvergence,     // The iteration did not converge within its budget.
};

std::string_view ToString(CareStatus status);

struct CareOptions {
  // Accept P when ‖Res‖_F / (‖AᵀP‖_F + ‖PA‖_F + ‖PGP‖_F + ‖Q‖_F) ≤ this (dimensionless).
  double residual_tolerance = 1e-9;
  // Require max Re λ(A − B K) ≤ −stability_margin · (1 + ‖A‖_F + ‖G‖_F) (dimensionless),
  // G = B R⁻¹ Bᵀ. Rejects the huge-norm, barely-stable P found near singular states.
  double stability_margin = 1e-8;
  int max_newton_iterations = 30;  // warm path (Newton–Kleinman) iteration budget
  int max_sign_iterations = 100;   // cold path (matrix sign function) iteration budget
  // false: the closed loop may be certified by a Lyapunov argument (cheap, rigorous; see
  // CareResult::closed_loop_real_is_bound), falling back to eigenvalues when that is
  // inconclusive. true: always compute the eigenvalues of A − B K (slower).
  bool compute_closed_loop_eigenvalues = false;
};

}  // namespace testbed::math
