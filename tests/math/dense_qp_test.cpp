#include "math/dense_qp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <optional>
#include <random>
#include <vector>

namespace testbed::math {
namespace {

// A problem with n variables and the given rows (each: normal, bound).
QpProblem Make(const Eigen::MatrixXd& h, const Eigen::VectorXd& g, const Eigen::MatrixXd& c, const Eigen::VectorXd& d) {
  QpProblem p;
  p.H = h;
  p.g = g;
  p.C = c;
  p.d = d;
  return p;
}

// The KKT conditions at the solver's answer: stationarity, primal and dual feasibility,
// complementary slackness.
void ExpectKkt(const QpProblem& p, const QpSolution& s, double tol = 1e-8) {
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  const Eigen::VectorXd x = s.x, lambda = s.lambda;
  const double scale = 1.0 + p.g.cwiseAbs().maxCoeff() + (p.C.rows() ? p.C.cwiseAbs().maxCoeff() : 0.0);
  const Eigen::VectorXd grad = Eigen::MatrixXd(p.H) * x + Eigen::VectorXd(p.g) -
                               (p.C.rows() ? Eigen::VectorXd(Eigen::MatrixXd(p.C).transpose() * lambda)
                                           : Eigen::VectorXd::Zero(x.size()));
  EXPECT_LT(grad.cwiseAbs().maxCoeff(), tol * scale) << "stationarity";
  for (int j = 0; j < p.C.rows(); ++j) {
    const double slack = p.C.row(j).dot(s.x) - p.d(j);
    EXPECT_GE(slack, -tol * (1 + std::abs(p.d(j)))) << "row " << j;
    EXPECT_GE(lambda(j), -tol) << "row " << j;
    EXPECT_LT(std::abs(lambda(j) * slack), tol * scale) << "row " << j;
  }
}

// The minimiser by brute force: every set of at most n rows taken as equalities; the KKT
// point with nonnegative multipliers that satisfies every row. Nothing when none does.
std::optional<Eigen::VectorXd> BruteForce(const QpProblem& p) {
  const int n = static_cast<int>(p.H.rows()), m = static_cast<int>(p.C.rows());
  for (int mask = 0; mask < (1 << m); ++mask) {
    std::vector<int> rows;
    for (int j = 0; j < m; ++j) {
      if (mask & (1 << j)) rows.push_back(j);
    }
    if (static_cast<int>(rows.size()) > n) continue;
    const int q = static_cast<int>(rows.size());
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + q, n + q);
    Eigen::VectorXd rhs(n + q);
    k.topLeftCorner(n, n) = p.H;
    rhs.head(n) = -Eigen::VectorXd(p.g);
    for (int i = 0; i < q; ++i) {
      k.block(0, n + i, n, 1) = -p.C.row(rows[i]).transpose();
      k.block(n + i, 0, 1, n) = p.C.row(rows[i]);
      rhs(n + i) = p.d(rows[i]);
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(k);
    if (lu.rank() < n + q) continue;  // dependent rows: another subset covers the point
    const Eigen::VectorXd sol = lu.solve(rhs);
    bool ok = true;
    for (int i = 0; i < q; ++i) ok = ok && sol(n + i) >= -1e-9;
    for (int j = 0; j < m; ++j) ok = ok && p.C.row(j).dot(sol.head(n)) - p.d(j) >= -1e-9 * (1 + std::abs(p.d(j)));
    if (ok) return Eigen::VectorXd(sol.head(n));
  }
  return std::nullopt;
}

QpProblem Random(std::mt19937* rng, int n, int m, bool feasible) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto gauss = [&](int r, int c) {
    Eigen::MatrixXd a(r, c);
    for (int i = 0; i < r; ++i) {
      for (int j = 0; j < c; ++j) a(i, j) = normal(*rng);
    }
    return a;
  };
  const Eigen::MatrixXd a = gauss(n, n);
  const Eigen::MatrixXd h = a.transpose() * a + 0.1 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::VectorXd g = gauss(n, 1);
  const Eigen::MatrixXd c = gauss(m, n);
  const Eigen::VectorXd x0 = gauss(n, 1);
  Eigen::VectorXd d = c * x0 + gauss(m, 1);  // some rows violated at the unconstrained minimum
  if (feasible) d = c * x0 - gauss(m, 1).cwiseAbs();  // x0 satisfies every row
  return Make(h, g, c, d);
}

TEST(DenseQp, UnconstrainedIsTheNewtonStep) {
  const QpProblem p = Make(Eigen::Matrix2d{{2, 0}, {0, 4}}, Eigen::Vector2d{-2, 4}, Eigen::MatrixXd(0, 2),
                           Eigen::VectorXd(0));
  const QpSolution s = SolveQp(p);
  ASSERT_EQ(s.status, QpStatus::kOptimal);
  EXPECT_NEAR(s.x(0), 1.0, 1e-15);
  EXPECT_NEAR(s.x(1), -1.0, 1e-15);
  EXPECT_EQ(s.iterations, 0);
}

TEST(DenseQp, ProjectsOntoAHalfPlane) {
  // min ½|x − (2, 2)|² s.t. x0 + x1 ≤ 2: the projection (1, 1), multiplier 1.
  const QpProblem p = Make(Eigen::Matrix2d::Identity(), Eigen::Vector2d{-2, -2}, Eigen::RowVector2d{-1, -1},
                           Eigen::VectorXd::Constant(1, -2));
  const QpSolution s = SolveQp(p);
  ExpectKkt(p, s);
  EXPECT_NEAR(s.x(0), 1.0, 1e-12);
  EXPECT_NEAR(s.lambda(0), 1.0, 1e-12);
  EXPECT_EQ(s.active, 1);
}

TEST(DenseQp, RandomFeasibleProblemsMeetKktAndBruteForce) {
  std::mt19937 rng(7);
  int constrained = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 4, m = trial % 9;
    const QpProblem p = Random(&rng, n, m, true);
    const QpSolution s = SolveQp(p);
    ExpectKkt(p, s);
    const std::optional<Eigen::VectorXd> x = BruteForce(p);
    ASSERT_TRUE(x) << trial;
    EXPECT_LT((Eigen::VectorXd(s.x) - *x).cwiseAbs().maxCoeff(), 1e-7 * (1 + x->cwiseAbs().maxCoeff())) << trial;
    constrained += s.active > 0;
  }
  EXPECT_GT(constrained, 100);  // the test exercises active sets, not only free minima
}

TEST(DenseQp, RandomProblemsAreSolvedOrProvedInfeasibleAsBruteForceSays) {
  std::mt19937 rng(11);
  int infeasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 3, m = 2 + trial % 8;  // more rows than variables: often infeasible
    QpProblem p = Random(&rng, n, m, false);
    // Half of them with a pair of opposite rows that cannot both hold.
    if (trial % 2 == 0) {
      p.C.row(1) = -p.C.row(0);
      p.d(1) = -p.d(0) + 0.5;
    }
    const QpSolution s = SolveQp(p);
    const std::optional<Eigen::VectorXd> x = BruteForce(p);
    if (x) {
      ExpectKkt(p, s);
      EXPECT_LT((Eigen::VectorXd(s.x) - *x).cwiseAbs().maxCoeff(), 1e-7 * (1 + x->cwiseAbs().maxCoeff())) << trial;
    } else {
      EXPECT_EQ(s.status, QpStatus::kInfeasible) << trial;
      ++infeasible;
    }
  }
  EXPECT_GT(infeasible, 150);
}

TEST(DenseQp, DegenerateVerticesAndRepeatedRows) {
  // Three lines through (1, 1), the minimiser of ½|x − (3, 3)|² over their intersection of
  // half-planes: more active rows than variables, and a row given twice.
  const Eigen::MatrixXd c{{-1, 0}, {0, -1}, {-1, -1}, {-1, -1}, {-2, -2}};
  const Eigen::VectorXd d{{-1, -1, -2, -2, -4}};
  const QpProblem p = Make(Eigen::Matrix2d::Identity(), Eigen::Vector2d{-3, -3}, c, d);
  const QpSolution s = SolveQp(p);
  ExpectKkt(p, s);
  EXPECT_NEAR(s.x(0), 1.0, 1e-12);
  EXPECT_NEAR(s.x(1), 1.0, 1e-12);
  EXPECT_LE(s.active, 2);  // at most n independent rows stay active
}

TEST(DenseQp, ContradictoryBoundsAreInfeasible) {
  // x ≥ 1 and x ≤ 0.
  const QpProblem p = Make(Eigen::MatrixXd::Identity(1, 1), Eigen::VectorXd::Zero(1), Eigen::MatrixXd{{1}, {-1}},
                           Eigen::VectorXd{{1, 0}});
  EXPECT_EQ(SolveQp(p).status, QpStatus::kInfeasible);
  // A zero row asking 0 ≥ 1.
  const QpProblem zero = Make(Eigen::MatrixXd::Identity(2, 2), Eigen::VectorXd::Zero(2), Eigen::MatrixXd::Zero(1, 2),
                              Eigen::VectorXd::Ones(1));
  EXPECT_EQ(SolveQp(zero).status, QpStatus::kInfeasible);
}

TEST(DenseQp, RefusesAnIndefiniteHessianAndBadSizes) {
  const QpProblem p = Make(Eigen::Matrix2d{{1, 0}, {0, -1}}, Eigen::Vector2d::Zero(), Eigen::MatrixXd(0, 2),
                           Eigen::VectorXd(0));
  EXPECT_EQ(SolveQp(p).status, QpStatus::kNotConvex);
  QpProblem bad = Make(Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero(), Eigen::MatrixXd(1, 2), Eigen::VectorXd(2));
  EXPECT_THROW(SolveQp(bad), std::invalid_argument);
}

TEST(DenseQp, ASlackedSafetyFilterProblem) {
  // The filter's shape: inputs u (2) and one slack δ (1): min |u − u_nom|² + ρδ² with a
  // barrier row a·u + δ ≥ b that the input bounds |u_i| ≤ 1 keep from meeting alone, δ ≥ 0.
  const double rho = 1e6;
  const Eigen::Matrix3d h = Eigen::Vector3d{2, 2, 2 * rho}.asDiagonal();
  const Eigen::Vector3d g = -2 * Eigen::Vector3d{0.5, 0.0, 0.0};  // u_nom = (0.5, 0)
  const Eigen::MatrixXd c{{1, 1, 1}, {-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, 1}};
  const Eigen::VectorXd d{{3, -1, -1, -1, -1, 0}};  // u0 + u1 + δ ≥ 3, |u| ≤ 1, δ ≥ 0
  const QpProblem p = Make(h, g, c, d);
  const QpSolution s = SolveQp(p);
  ExpectKkt(p, s, 1e-6);
  EXPECT_NEAR(s.x(0), 1.0, 1e-9);
  EXPECT_NEAR(s.x(1), 1.0, 1e-9);
  EXPECT_NEAR(s.x(2), 1.0, 1e-9);  // the slack takes what the bounds cannot
}

}  // namespace
}  // namespace testbed::math
