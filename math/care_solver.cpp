// The CARE solver's entry points: the cold path (sign function, then Newton), the warm
// path (Newton from P0, the cold path when P0 does not stabilise), the 5×2 sequence form
// with its in-place warm start, and the conversions between the MatrixXd API and the
// stages' templates (fixed-size for n = 5, m = 2, dynamic otherwise).
#include "math/care_solver.h"

#include <Eigen/Cholesky>
#include <limits>
#include <stdexcept>

#include "math/care_acceptance.h"
#include "math/care_newton.h"
#include "math/care_problem.h"
#include "math/care_sign_function.h"
#include "math/dense_kernels.h"

namespace testbed::math {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int X = Eigen::Dynamic;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat52 = Eigen::Matrix<double, 5, 2>;
using Mat2 = Eigen::Matrix<double, 2, 2>;

template <int N, int M>
CareOutcome<N, M> ColdSolve(const CareProblem<N, M>& p, const CareOptions& options,
                            LyapunovSolver<N>* lyapunov) {
  CareIterate<N, M> x = MakeIterate(p);
  int sign_iterations = 0;
  const CareStatus sign = SignFunctionSolve(p, options, &x.P, &sign_iterations);
  if (sign != CareStatus::kOk) {
    CareOutcome<N, M> out = FailedOutcome<N, M>(p.n(), p.m(), sign);
    out.iterations = sign_iterations;
    return out;
  }
  EvaluateIterate(p, &x);
  const NewtonReport newton = NewtonRefine(p, options, &x, lyapunov);
  CareOutcome<N, M> out;
  AcceptCandidate(p, options, x, &out);
  out.iterations = sign_iterations + newton.iterations;
  PoisonUnlessOk(&out);
  return out;
}

// Newton–Kleinman from P0 when P0 stabilises, else the cold path. With Q ≻ 0 the check is
// the Kleinman gate inside Newton; otherwise it is done up front (Lyapunov certificate,
// eigenvalues when that is inconclusive). The previous solve's operator (may be null) is
// only tried behind the gate: when the chord step it gave leads to a start the gate
// rejects, Newton is rerun from P0 itself.
template <int N, int M>
CareOutcome<N, M> WarmSolve(const CareProblem<N, M>& p, const typename CareTypes<N, M>::MatN& P0,
                            const CareOptions& options, LyapunovSolver<N>* lyapunov,
                            const LyapunovSolver<N>* previous = nullptr) {
  int spent = 0;
  if (Finite(P0)) {
    CareIterate<N, M> x = MakeIterate(p);
    const auto start = [&] {
      x.P = 0.5 * (P0 + P0.transpose());
      EvaluateIterate(p, &x);
    };
    start();
    double max_real = 0;
    bool is_bound = false;
    const bool gate = p.q_positive_definite;
    if (gate || ClosedLoopStable(p, options, x.P, x.K, x.Acl, 0.0, &max_real, &is_bound)) {
      NewtonReport newton =
          NewtonRefine(p, options, &x, lyapunov, gate ? previous : nullptr, gate);
      if (newton.gate_failed && newton.used_previous) {
        spent = newton.iterations;
        start();
        newton = NewtonRefine<N, M>(p, options, &x, lyapunov, nullptr, gate);
      }
      spent += newton.iterations;
      if (newton.converged) {
        CareOutcome<N, M> out;
        AcceptCandidate(p, options, x, &out);
        out.iterations = spent;
        out.used_warm_start = true;
        if (out.status == CareStatus::kOk) return out;
      }
    }
  }
  CareOutcome<N, M> out = ColdSolve(p, options, lyapunov);
  out.iterations += spent;
  return out;
}

// Builds the N×M problem and hands it to `solve`; invalid input never reaches a solver.
template <int N, int M, class Solve>
CareOutcome<N, M> BuildAndSolve(const typename CareTypes<N, M>::MatN& A,
                                const typename CareTypes<N, M>::MatNM& B,
                                const typename CareTypes<N, M>::MatN& Q,
                                const typename CareTypes<N, M>::MatM& R,
                                const CareOptions& options, Solve solve) {
  CareProblem<N, M> p;
  if (!BuildCareProblem(A, B, Q, R, options, &p)) {
    return FailedOutcome<N, M>(static_cast<int>(B.rows()), static_cast<int>(B.cols()),
                               CareStatus::kInvalidInput);
  }
  return solve(p);
}

// The stateless entry points: the Newton operator lives on the stack.
template <int N, int M>
CareOutcome<N, M> Cold(const typename CareTypes<N, M>::MatN& A,
                       const typename CareTypes<N, M>::MatNM& B,
                       const typename CareTypes<N, M>::MatN& Q,
                       const typename CareTypes<N, M>::MatM& R, const CareOptions& options) {
  return BuildAndSolve<N, M>(A, B, Q, R, options, [&](const CareProblem<N, M>& p) {
    LyapunovSolver<N> lyapunov(p.n(), ZeroRows(p.B));
    return ColdSolve(p, options, &lyapunov);
  });
}

template <int N, int M>
CareOutcome<N, M> Warm(const typename CareTypes<N, M>::MatN& A,
                       const typename CareTypes<N, M>::MatNM& B,
                       const typename CareTypes<N, M>::MatN& Q,
                       const typename CareTypes<N, M>::MatM& R,
                       const typename CareTypes<N, M>::MatN& P0, const CareOptions& options) {
  return BuildAndSolve<N, M>(A, B, Q, R, options, [&](const CareProblem<N, M>& p) {
    LyapunovSolver<N> lyapunov(p.n(), ZeroRows(p.B));
    return WarmSolve(p, P0, options, &lyapunov);
  });
}

template <class Result, int N, int M>
Result ToResult(const CareOutcome<N, M>& o) {
  Result r;
  r.P = o.P;
  r.K = o.K;
  r.status = o.status;
  r.relative_residual = o.relative_residual;
  r.max_closed_loop_real = o.max_closed_loop_real;
  r.iterations = o.iterations;
  r.used_warm_start = o.used_warm_start;
  r.closed_loop_real_is_bound = o.closed_loop_real_is_bound;
  return r;
}

CareResult InvalidDynamic(Eigen::Index n, Eigen::Index m, bool sized) {
  CareResult r;
  r.status = CareStatus::kInvalidInput;
  if (sized) {
    r.P = Eigen::MatrixXd::Constant(n, n, kNaN);
    r.K = Eigen::MatrixXd::Constant(m, n, kNaN);
  }
  return r;
}

bool ConsistentSizes(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows(), m = B.cols();
  return n >= 1 && m >= 1 && A.cols() == n && B.rows() == n && Q.rows() == n &&
         Q.cols() == n && R.rows() == m && R.cols() == m;
}

bool Is5x2(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return A.rows() == 5 && B.cols() == 2;
}

}  // namespace

std::string_view ToString(CareStatus status) {
  switch (status) {
    case CareStatus::kOk: return "ok";
    case CareStatus::kInvalidInput: return "invalid_input";
    case CareStatus::kNotStabilising: return "not_stabilising";
    case CareStatus::kResidualTooLarge: return "residual_too_large";
    case CareStatus::kNoConvergence: return "no_convergence";
  }
  return "unknown";
}

CareResult5x2 SolveCare5x2(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R,
                           const CareOptions& options) {
  return ToResult<CareResult5x2>(Cold<5, 2>(A, B, Q, R, options));
}

CareResult5x2 SolveCareWarm5x2(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R,
                               const Mat5& P0, const CareOptions& options) {
  return ToResult<CareResult5x2>(Warm<5, 2>(A, B, Q, R, P0, options));
}

CareResult5x2 SolveCareWarm5x2(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R,
                               CareWarmStart5x2* warm, const CareOptions& options) {
  if (warm == nullptr) throw std::invalid_argument("SolveCareWarm5x2: the warm start is null");
  const LyapunovSolver<5>* previous =
      warm->has_operator_ ? &warm->operators_[static_cast<size_t>(warm->current_)] : nullptr;
  LyapunovSolver<5>* scratch = &warm->operators_[static_cast<size_t>(1 - warm->current_)];
  const CareOutcome<5, 2> out =
      BuildAndSolve<5, 2>(A, B, Q, R, options, [&](const CareProblem<5, 2>& p) {
        scratch->Reset(5, ZeroRows(p.B));
        return warm->has_p_ ? WarmSolve(p, warm->p_, options, scratch, previous)
                            : ColdSolve(p, options, scratch);
      });
  if (out.status == CareStatus::kOk) {
    warm->p_ = out.P;
    warm->has_p_ = true;
    // When this solve factored nothing (its start was accurate enough), the previous
    // operator stays the one handed on.
    if (scratch->factored()) {
      warm->current_ = 1 - warm->current_;
      warm->has_operator_ = true;
    }
  }
  return ToResult<CareResult5x2>(out);
}

CareResult SolveCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                     const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                     const CareOptions& options) {
  if (!ConsistentSizes(A, B, Q, R)) return InvalidDynamic(0, 0, false);
  if (Is5x2(A, B)) return ToResult<CareResult>(Cold<5, 2>(A, B, Q, R, options));
  return ToResult<CareResult>(Cold<X, X>(A, B, Q, R, options));
}

CareResult SolveCareWarm(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                         const Eigen::MatrixXd& P0, const CareOptions& options) {
  if (!ConsistentSizes(A, B, Q, R)) return InvalidDynamic(0, 0, false);
  const Eigen::Index n = A.rows(), m = B.cols();
  if (P0.rows() != n || P0.cols() != n) return InvalidDynamic(n, m, true);
  if (Is5x2(A, B)) return ToResult<CareResult>(Warm<5, 2>(A, B, Q, R, P0, options));
  return ToResult<CareResult>(Warm<X, X>(A, B, Q, R, P0, options));
}

double CareRelativeResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                            const Eigen::MatrixXd& P) {
  if (!ConsistentSizes(A, B, Q, R) || P.rows() != A.rows() || P.cols() != A.rows())
    return kNaN;
  const Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) return kNaN;
  // PGP = (L⁻¹BᵀPᵀ)ᵀ(L⁻¹BᵀP) with R = LLᵀ: same quantity as P·G·P, but without the
  // cancellation of the explicit product (see EvaluateIterate), so that the residual of
  // an accurate P is not swamped by the evaluation's own rounding.
  const Eigen::MatrixXd Y1 = llt.matrixL().solve(B.transpose() * P.transpose());
  const Eigen::MatrixXd Y2 = llt.matrixL().solve(B.transpose() * P);
  const Eigen::MatrixXd AtP = A.transpose() * P;
  const Eigen::MatrixXd PA = P * A;
  const Eigen::MatrixXd PGP = Y1.transpose() * Y2;
  const double num = (AtP + PA - PGP + Q).norm();
  const double den = AtP.norm() + PA.norm() + PGP.norm() + Q.norm();
  if (den > 0) return num / den;
  return num == 0 ? 0.0 : std::numeric_limits<double>::infinity();
}

}  // namespace testbed::math
