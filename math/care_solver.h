// Stabilising solution of the continuous-time algebraic Riccati equation (CARE)
//   Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q = 0
// for small dense systems (n ≤ ~12, m ≤ ~6). The solver checks its own answer and
// reports a status instead of returning a garbage P near non-stabilisable pairs.
#pragma once

#include <Eigen/Core>
#include <array>

#include "math/care_options.h"
#include "math/lyapunov_solver.h"

namespace testbed::math {

// When status is not kOk, P and K are filled with NaN (sized n×n and m×n when the input
// sizes were consistent, empty otherwise) so that a rejected answer cannot be used by mistake.
struct CareResult {
  Eigen::MatrixXd P;            // n×n stabilising solution (valid only when status is kOk)
  Eigen::MatrixXd K;            // m×n gain R⁻¹ Bᵀ P (valid only when status is kOk)
  CareStatus status = CareStatus::kNoConvergence;
  double relative_residual = 0; // as defined in CareOptions (dimensionless)
  double max_closed_loop_real = 0;  // max Re λ(A − B K) (1/s), or a bound: see below
  int iterations = 0;           // sign, Newton and chord steps, incl. a failed warm try
  bool used_warm_start = false; // true when the warm path produced the answer
  // true: max_closed_loop_real is a certified upper bound on max Re λ(A − B K) from the
  // Lyapunov certificate (P ≻ 0 and (A−BK+μI)ᵀP + P(A−BK+μI) ≺ 0, with rounding
  // accounted for), not the eigenvalue itself; false: it was computed from eigenvalues.
  bool closed_loop_real_is_bound = false;
};

// Cold path: matrix sign function of the Hamiltonian, then Newton refinement. Robust
// from scratch. Never throws for numerical trouble: it reports it in status.
CareResult SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const CareOptions& options = {});

// Warm path: Newton–Kleinman started from P0 (e.g. the previous control step's P).
// Falls back to the cold path when P0 does not stabilise or Newton fails. Whether A − BK₀
// is Hurwitz is checked before iterating on: with Q ≻ 0 by the first Newton iterate being
// positive definite (Kleinman/Lyapunov), otherwise by a Lyapunov certificate or the
// eigenvalues. P0 of the wrong size is kInvalidInput; a non-finite P0 is not a usable
// start and goes to the cold path.
CareResult SolveCareWarm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                         const Eigen::MatrixXd& P0, const CareOptions& options = {});

// Relative residual of a candidate P, as defined in CareOptions (P need not be symmetric).
// NaN when the sizes are inconsistent or R is not positive definite.
double CareRelativeResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P);

// ---- Fixed-size fast path for the SDRE controller's n = 5, m = 2 problem ----
// Same algorithms, checks, options and statuses as SolveCare / SolveCareWarm, but on
// fixed-size Eigen types: no heap allocation at all. (SolveCare/SolveCareWarm dispatch to
// the same code for n = 5, m = 2; only their MatrixXd result allocates.) The names differ
// so that calls mixing fixed and dynamic arguments stay unambiguous.
struct CareResult5x2 {
  Eigen::Matrix<double, 5, 5> P = Eigen::Matrix<double, 5, 5>::Zero();  // as CareResult::P
  Eigen::Matrix<double, 2, 5> K = Eigen::Matrix<double, 2, 5>::Zero();  // as CareResult::K
  CareStatus status = CareStatus::kNoConvergence;
  double relative_residual = 0;     // dimensionless
  double max_closed_loop_real = 0;  // 1/s, see CareResult
  int iterations = 0;
  bool used_warm_start = false;
  bool closed_loop_real_is_bound = false;
};

CareResult5x2 SolveCare5x2(const Eigen::Matrix<double, 5, 5>& A,
                           const Eigen::Matrix<double, 5, 2>& B,
                           const Eigen::Matrix<double, 5, 5>& Q,
                           const Eigen::Matrix<double, 2, 2>& R,
                           const CareOptions& options = {});

CareResult5x2 SolveCareWarm5x2(const Eigen::Matrix<double, 5, 5>& A,
                               const Eigen::Matrix<double, 5, 2>& B,
                               const Eigen::Matrix<double, 5, 5>& Q,
                               const Eigen::Matrix<double, 2, 2>& R,
                               const Eigen::Matrix<double, 5, 5>& P0,
                               const CareOptions& options = {});

// What the solves of one sequence (successive SDRE steps) hand on: the last accepted P
// and the factored Lyapunov operator of its last Newton step. A warm solve takes one chord
// step with that operator first (a back substitution instead of an elimination) and keeps
// it only when it lowers the residual, so a stale or unrelated start is safe. Updated in
// place by SolveCareWarm5x2: it holds two operators, the last solve's and the room for the
// next one's, so that no solve copies one. A plain copyable value, valid in the process
// that made it (an operator refers to the solver's static tables); default-constructed it
// is empty (the first solve takes the cold path).
class CareWarmStart5x2 {
 public:
  CareWarmStart5x2() = default;
  explicit CareWarmStart5x2(const Eigen::Matrix<double, 5, 5>& P) : p_(P), has_p_(true) {}

  bool has_p() const { return has_p_; }
  const Eigen::Matrix<double, 5, 5>& P() const { return p_; }  // zero unless has_p()
  bool has_operator() const { return has_operator_; }

 private:
  friend CareResult5x2 SolveCareWarm5x2(const Eigen::Matrix<double, 5, 5>& A,
                                        const Eigen::Matrix<double, 5, 2>& B,
                                        const Eigen::Matrix<double, 5, 5>& Q,
                                        const Eigen::Matrix<double, 2, 2>& R,
                                        CareWarmStart5x2* warm, const CareOptions& options);
  Eigen::Matrix<double, 5, 5> p_ = Eigen::Matrix<double, 5, 5>::Zero();
  bool has_p_ = false;
  bool has_operator_ = false;  // operators_[current_] is factored
  int current_ = 0;            // operators_[1 − current_] receives the next solve's
  std::array<LyapunovSolver<5>, 2> operators_;
};

// Sequence form of SolveCareWarm5x2: starts from warm->P() (the cold path when it has no
// P) and also uses its operator; on kOk *warm then holds this solve's P and operator,
// otherwise it is left as it was (the next step retries from the last good P).
// Throws std::invalid_argument when warm is null.
CareResult5x2 SolveCareWarm5x2(const Eigen::Matrix<double, 5, 5>& A,
                               const Eigen::Matrix<double, 5, 2>& B,
                               const Eigen::Matrix<double, 5, 5>& Q,
                               const Eigen::Matrix<double, 2, 2>& R, CareWarmStart5x2* warm,
                               const CareOptions& options = {});

}  // namespace testbed::math
