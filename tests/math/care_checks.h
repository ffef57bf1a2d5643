// Checks shared by the CARE solver's tests: a valid stabilising answer (residual,
// symmetry, Hurwitz closed loop, K = R⁻¹BᵀP) and the closed-loop margin the solver promises.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "math/care_solver.h"

namespace testbed::math::care_checks {

using Eigen::MatrixXd;

inline double MaxRealClosedLoop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& K) {
  return Eigen::EigenSolver<MatrixXd>(A - B * K, false).eigenvalues().real().maxCoeff();
}

// r: a CareResult or a CareResult5x2.
template <class Result>
void ExpectValidSolution(const Result& r, const MatrixXd& A, const MatrixXd& B,
                         const MatrixXd& Q, const MatrixXd& R, double tol = 1e-9) {
  ASSERT_EQ(r.status, CareStatus::kOk) << ToString(r.status);
  EXPECT_LE(CareRelativeResidual(A, B, Q, R, r.P), tol);
  EXPECT_LE((r.P - r.P.transpose()).norm(), 1e-12 * (1 + r.P.norm()));
  EXPECT_LT(MaxRealClosedLoop(A, B, r.K), 0.0);
  EXPECT_TRUE(r.K.isApprox(R.llt().solve(B.transpose() * r.P), 1e-10));
}

// The acceptance margin the solver promises for kOk (CareOptions::stability_margin).
inline double Margin(const MatrixXd& A, const MatrixXd& B, const MatrixXd& R,
              const CareOptions& o = {}) {
  const MatrixXd G = B * R.llt().solve(B.transpose());
  return o.stability_margin * (1.0 + A.norm() + G.norm());
}

}  // namespace testbed::math::care_checks
