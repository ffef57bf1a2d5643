// The data every stage of the Riccati solver shares, as templates on the sizes (N, M):
// fixed for the SDRE's n = 5, m = 2 problem (no heap allocation), Eigen::Dynamic for every
// other size. CareProblem is the validated input with its derived quantities, CareIterate
// one candidate P with its residual, CareOutcome the answer on the template's own types.
#pragma once

#include <Eigen/Core>
#include <limits>

#include "math/care_options.h"

namespace testbed::math {

template <int N, int M>
struct CareTypes {
  static constexpr int kTwiceN = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N;
  using MatN = Eigen::Matrix<double, N, N>;
  using MatNM = Eigen::Matrix<double, N, M>;
  using MatMN = Eigen::Matrix<double, M, N>;
  using MatM = Eigen::Matrix<double, M, M>;
  using Mat2N = Eigen::Matrix<double, kTwiceN, kTwiceN>;
  using Mat2NxN = Eigen::Matrix<double, kTwiceN, N>;
};

template <int N, int M>
struct CareProblem {
  using T = CareTypes<N, M>;
  typename T::MatN A, Q, G;    // G = B R⁻¹ Bᵀ
  typename T::MatNM B;
  typename T::MatM R;
  typename T::MatMN l_inv_bt;  // L⁻¹Bᵀ with R = LLᵀ: Y = L⁻¹BᵀP gives PGP = YᵀY
  typename T::MatMN r_inv_bt;  // R⁻¹Bᵀ: K = R⁻¹BᵀP
  double norm_a = 0, norm_b = 0, norm_g = 0, norm_q = 0;  // Frobenius norms
  double margin = 0;  // μ = stability_margin·(1 + ‖A‖_F + ‖G‖_F) (1/s)
  bool q_positive_definite = false;
  int n() const { return static_cast<int>(A.rows()); }
  int m() const { return static_cast<int>(B.cols()); }
};

// Everything Newton needs at one iterate P: F(P) = AᵀP + PA − PGP + Q (symmetrised), its
// relative residual (CareOptions), K = R⁻¹BᵀP and A − BK.
template <int N, int M>
struct CareIterate {
  typename CareTypes<N, M>::MatN P, F, Acl;
  typename CareTypes<N, M>::MatMN K;
  double residual = std::numeric_limits<double>::infinity();  // dimensionless
};

// The solver's answer, as CareResult (care_solver.h) describes it.
template <int N, int M>
struct CareOutcome {
  typename CareTypes<N, M>::MatN P;
  typename CareTypes<N, M>::MatMN K;
  CareStatus status = CareStatus::kNoConvergence;
  double relative_residual = 0;     // dimensionless
  double max_closed_loop_real = 0;  // 1/s
  int iterations = 0;
  bool used_warm_start = false;
  bool closed_loop_real_is_bound = false;
};

// Checks the inputs (sizes already match; finite; Q, R symmetric to 1e-12 relative;
// Q ⪰ 0 to 1e-12·‖Q‖_F; R ≻ 0; valid options) and fills *p. False: invalid input.
// Defined for (5, 2) and (Eigen::Dynamic, Eigen::Dynamic), as are the stages' templates.
template <int N, int M>
bool BuildCareProblem(const typename CareTypes<N, M>::MatN& A,
                      const typename CareTypes<N, M>::MatNM& B,
                      const typename CareTypes<N, M>::MatN& Q,
                      const typename CareTypes<N, M>::MatM& R, const CareOptions& options,
                      CareProblem<N, M>* p);

// An iterate of the problem's sizes, its entries unset.
template <int N, int M>
CareIterate<N, M> MakeIterate(const CareProblem<N, M>& p) {
  CareIterate<N, M> x;
  x.P.resize(p.n(), p.n());
  x.F.resize(p.n(), p.n());
  x.Acl.resize(p.n(), p.n());
  x.K.resize(p.m(), p.n());
  return x;
}

// Fills x's F, K, Acl and residual from x.P. PGP is formed as YᵀY with Y = L⁻¹BᵀP, never
// as (PG)P: when BᵀP is much smaller than ‖B‖‖P‖ (ill-conditioned problems, huge P) the
// explicit product loses orders of magnitude to cancellation and sets a residual floor
// far above rounding level. (In the header: Newton calls it in its innermost loop.)
template <int N, int M>
void EvaluateIterate(const CareProblem<N, M>& p, CareIterate<N, M>* x) {
  using T = CareTypes<N, M>;
  typename T::MatMN Y;
  Y.noalias() = p.l_inv_bt * x->P;
  x->K.noalias() = p.r_inv_bt * x->P;
  typename T::MatN PA, PGP;
  PA.noalias() = x->P * p.A;
  PGP.noalias() = Y.transpose() * Y;
  x->F = PA.transpose() + PA + p.Q - 0.5 * (PGP + PGP.transpose());
  x->Acl = p.A;
  x->Acl.noalias() -= p.B * x->K;
  const double den = 2.0 * PA.norm() + PGP.norm() + p.norm_q;  // ‖AᵀP‖ = ‖PA‖, P = Pᵀ
  const double num = x->F.norm();
  x->residual =
      den > 0 ? num / den : (num == 0 ? 0.0 : std::numeric_limits<double>::infinity());
}

// Rows of B that are exactly zero: there A − BK equals A for every K.
template <class MatNM>
Eigen::Matrix<bool, MatNM::RowsAtCompileTime, 1> ZeroRows(const MatNM& B) {
  Eigen::Matrix<bool, MatNM::RowsAtCompileTime, 1> zero(B.rows());
  for (Eigen::Index i = 0; i < B.rows(); ++i) zero(i) = (B.row(i).array() == 0.0).all();
  return zero;
}

// A rejected answer: P and K (n×n, m×n) NaN-filled so that they cannot be used by mistake.
template <int N, int M>
CareOutcome<N, M> FailedOutcome(int n, int m, CareStatus status) {
  CareOutcome<N, M> out;
  out.P = CareTypes<N, M>::MatN::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
  out.K = CareTypes<N, M>::MatMN::Constant(m, n, std::numeric_limits<double>::quiet_NaN());
  out.status = status;
  return out;
}

template <int N, int M>
void PoisonUnlessOk(CareOutcome<N, M>* out) {
  if (out->status == CareStatus::kOk) return;
  out->P.setConstant(std::numeric_limits<double>::quiet_NaN());
  out->K.setConstant(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace testbed::math
