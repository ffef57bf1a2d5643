// BuildCareProblem: input checks and the derived quantities (G, L⁻¹Bᵀ, R⁻¹Bᵀ, norms).
#include "math/care_problem.h"

#include <cmath>

#include "math/dense_kernels.h"

namespace testbed::math {
namespace {

constexpr double kSymmetryTol = 1e-12;  // relative asymmetry accepted in Q and R
constexpr double kPsdTol = 1e-12;       // relative negative eigenvalue accepted in Q

bool ValidOptions(const CareOptions& o) {
  return std::isfinite(o.residual_tolerance) && o.residual_tolerance > 0 &&
         std::isfinite(o.stability_margin) && o.stability_margin >= 0 &&
         o.max_newton_iterations >= 0 && o.max_sign_iterations >= 0;
}

}  // namespace

template <int N, int M>
bool BuildCareProblem(const typename CareTypes<N, M>::MatN& A,
                      const typename CareTypes<N, M>::MatNM& B,
                      const typename CareTypes<N, M>::MatN& Q,
                      const typename CareTypes<N, M>::MatM& R, const CareOptions& options,
                      CareProblem<N, M>* p) {
  if (!ValidOptions(options)) return false;
  if (!Finite(A) || !Finite(B) || !Finite(Q) || !Finite(R)) return false;
  if (!NearlySymmetric(Q, kSymmetryTol) || !NearlySymmetric(R, kSymmetryTol)) return false;
  p->A = A;
  p->B = B;
  p->Q = 0.5 * (Q + Q.transpose());
  p->R = 0.5 * (R + R.transpose());
  if (!PositiveSemidefinite(p->Q, kPsdTol, &p->q_positive_definite)) return false;
  typename CareTypes<N, M>::MatM L(p->R.rows(), p->R.cols());
  if (!Cholesky(p->R, &L)) return false;
  p->l_inv_bt = p->B.transpose();
  SolveLower(L, &p->l_inv_bt);
  p->r_inv_bt = p->l_inv_bt;
  SolveLowerTransposed(L, &p->r_inv_bt);
  // G = Yᵀ Y with Y = L⁻¹ Bᵀ: symmetric PSD by construction.
  const typename CareTypes<N, M>::MatMN& Y = p->l_inv_bt;
  p->G.noalias() = Y.transpose() * Y;
  p->G = 0.5 * (p->G + p->G.transpose()).eval();
  if (!Finite(p->G) || !Finite(p->r_inv_bt)) return false;  // R numerically singular
  p->norm_a = p->A.norm();
  p->norm_b = p->B.norm();
  p->norm_g = p->G.norm();
  p->norm_q = p->Q.norm();
  p->margin = options.stability_margin * (1.0 + p->norm_a + p->norm_g);
  return true;
}

template bool BuildCareProblem<5, 2>(const Eigen::Matrix<double, 5, 5>&,
                                     const Eigen::Matrix<double, 5, 2>&,
                                     const Eigen::Matrix<double, 5, 5>&,
                                     const Eigen::Matrix<double, 2, 2>&, const CareOptions&,
                                     CareProblem<5, 2>*);
template bool BuildCareProblem<Eigen::Dynamic, Eigen::Dynamic>(
    const Eigen::MatrixXd&, const Eigen::MatrixXd&, const Eigen::MatrixXd&,
    const Eigen::MatrixXd&, const CareOptions&, CareProblem<Eigen::Dynamic, Eigen::Dynamic>*);

}  // namespace testbed::math
