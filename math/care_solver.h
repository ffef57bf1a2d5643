// Stabilising solution of the continuous-time algebraic Riccati equation (CARE)
//   Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q = 0
// for small dense systems (n ≤ ~12, m ≤ ~6). The solver checks its own answer and
// reports a status instead of returning a garbage P near non-stabilisable pairs.
#pragma once

#include <Eigen/Dense>
#include <string_view>

namespace testbed::math {

enum class CareStatus {
  kOk,                // P is symmetric, residual within tolerance, A − B K Hurwitz.
  kInvalidInput,      // Wrong sizes, non-finite entries, R not positive definite, Q not PSD.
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
};

struct CareResult {
  Eigen::MatrixXd P;            // n×n stabilising solution (valid only when status is kOk)
  Eigen::MatrixXd K;            // m×n gain R⁻¹ Bᵀ P (valid only when status is kOk)
  CareStatus status = CareStatus::kNoConvergence;
  double relative_residual = 0; // as defined in CareOptions (dimensionless)
  double max_closed_loop_real = 0;  // max Re λ(A − B K) (1/s)
  int iterations = 0;           // iterations spent (sign + Newton)
  bool used_warm_start = false; // true when the warm path produced the answer
};

// Cold path: matrix sign function of the Hamiltonian, then Newton refinement. Robust
// from scratch. Never throws for numerical trouble: it reports it in status.
CareResult SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const CareOptions& options = {});

// Warm path: Newton–Kleinman started from P0 (e.g. the previous control step's P).
// Falls back to the cold path when P0 does not stabilise or Newton fails.
CareResult SolveCareWarm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                         const Eigen::MatrixXd& P0, const CareOptions& options = {});

// Relative residual of a candidate P, as defined in CareOptions.
double CareRelativeResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P);

}  // namespace testbed::math
