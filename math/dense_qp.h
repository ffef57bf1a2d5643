// A small dense strictly convex quadratic program, solved exactly by the dual active-set
// method of Goldfarb & Idnani ("A numerically stable dual method for solving strictly
// convex quadratic programs", Math. Programming 27, 1983):
//
//   minimise ½ xᵀHx + gᵀx   subject to   C x ≥ d   (row-wise),   H symmetric positive definite.
//
// For the safety filter's QPs: few variables (the inputs and one slack per barrier row),
// more constraints than variables. The method starts at the unconstrained minimum and
// adds the most violated constraint each step, dropping those whose multipliers would turn
// negative; it ends at the optimum, or proves the constraints infeasible (a violated row
// whose normal lies in the cone of the active ones). The active set's factorisation is
// recomputed each step from H's Cholesky factor (n ≤ 16: cheaper to write exactly than
// Givens updates, and no drift). No Debian 12 package offers such a solver for C++ (see
// issue 17); fixed maximum sizes: no allocation. No I/O.
#pragma once

#include <Eigen/Core>

namespace testbed::math {

inline constexpr int kQpMaxVars = 16;   // variables
inline constexpr int kQpMaxRows = 64;   // inequality rows

using QpMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kQpMaxVars, kQpMaxVars>;
using QpVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kQpMaxVars, 1>;
using QpRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kQpMaxRows, kQpMaxVars>;
using QpRowVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kQpMaxRows, 1>;

struct QpProblem {
  QpMatrix H;    // n × n, symmetric positive definite
  QpVector g;    // n
  QpRows C;      // m × n: the constraint normals
  QpRowVector d; // m
};

enum class QpStatus {
  kOptimal,         // x is the minimiser; lambda its multipliers
  kInfeasible,      // no x satisfies C x ≥ d (x, lambda: the last iterate)
  kNotConvex,       // H is not (numerically) positive definite
  kIterationLimit,  // stopped after kQpMaxIterations steps (cycling on a degenerate problem)
};
const char* QpStatusName(QpStatus status);

inline constexpr int kQpMaxIterations = 4 * (kQpMaxVars + kQpMaxRows);

struct QpSolution {
  QpStatus status = QpStatus::kOptimal;
  QpVector x;          // n
  QpRowVector lambda;  // m: ≥ 0, zero on the rows not active at x
  int iterations = 0;  // constraints added or dropped
  int active = 0;      // rows in the final active set
};

// Solves `problem` (n ≤ kQpMaxVars, m ≤ kQpMaxRows; std::invalid_argument otherwise).
// A row counts as satisfied when C_j x − d_j ≥ −feasibility_tolerance·max(1, |d_j|).
QpSolution SolveQp(const QpProblem& problem, double feasibility_tolerance = 1e-10);

}  // namespace testbed::math
