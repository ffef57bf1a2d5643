#include "math/dense_qp.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace testbed::math {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The active set: row indices and their multipliers, in the order they were added.
struct ActiveSet {
  std::array<int, kQpMaxVars> rows{};
  std::array<double, kQpMaxVars> u{};
  int q = 0;

  void Add(int row, double multiplier) {
    rows[static_cast<size_t>(q)] = row;
    u[static_cast<size_t>(q)] = multiplier;
    ++q;
  }
  void Drop(int k) {
    for (int i = k; i + 1 < q; ++i) {
      rows[static_cast<size_t>(i)] = rows[static_cast<size_t>(i) + 1];
      u[static_cast<size_t>(i)] = u[static_cast<size_t>(i) + 1];
    }
    --q;
  }
};

// The step of adding row `normal` to the active set, in Goldfarb and Idnani's terms:
// z = H⁻¹(I − N N*) n⁺ moves x along the constraints kept active, r = N* n⁺ changes their
// multipliers. With B = J0ᵀN = Q₁R (J0 = L⁻ᵀ, H = LLᵀ) and J = J0 Q: z = J₂J₂ᵀn⁺ and
// r = R⁻¹J₁ᵀn⁺.
struct Step {
  QpVector z;
  QpVector r;  // q entries
};

Step StepFor(const QpProblem& p, const QpMatrix& j0, const ActiveSet& active, const QpVector& normal) {
  const auto n = static_cast<int>(p.H.rows());
  const int q = active.q;
  Step s;
  if (q == 0) {
    s.z = j0 * (j0.transpose() * normal);
    s.r.resize(0);
    return s;
  }
  QpMatrix b(n, q);
  for (int i = 0; i < q; ++i) b.col(i) = j0.transpose() * p.C.row(active.rows[static_cast<size_t>(i)]).transpose();
  const Eigen::HouseholderQR<QpMatrix> qr(b);
  const QpMatrix j = j0 * QpMatrix(qr.householderQ());
  const QpVector dvec = j.transpose() * normal;
  s.z = j.rightCols(n - q) * dvec.tail(n - q);
  s.r = qr.matrixQR().topLeftCorner(q, q).triangularView<Eigen::Upper>().solve(dvec.head(q));
  return s;
}

double Slack(const QpProblem& p, const QpVector& x, int row) { return p.C.row(row).dot(x) - p.d(row); }

double Tolerance(const QpProblem& p, int row, double tol) { return -tol * std::max(1.0, std::abs(p.d(row))); }

// The row most violated (by its distance to the plane, not its raw residual), or −1.
int MostViolated(const QpProblem& p, const QpVector& x, const ActiveSet& active, double tol) {
  int worst = -1;
  double worst_distance = 0.0;
  for (int row = 0; row < p.C.rows(); ++row) {
    bool is_active = false;
    for (int i = 0; i < active.q; ++i) is_active = is_active || active.rows[static_cast<size_t>(i)] == row;
    if (is_active) continue;
    const double s = Slack(p, x, row);
    if (s >= Tolerance(p, row, tol)) continue;
    const double norm = p.C.row(row).norm();
    const double distance = norm > 0 ? s / norm : -kInf;  // a zero row with d > 0: violated for ever
    if (worst < 0 || distance < worst_distance) {
      worst = row;
      worst_distance = distance;
    }
  }
  return worst;
}

void Finish(const ActiveSet& active, QpStatus status, QpSolution* s) {
  s->status = status;
  s->lambda.setZero();
  for (int i = 0; i < active.q; ++i) s->lambda(active.rows[static_cast<size_t>(i)]) = active.u[static_cast<size_t>(i)];
  s->active = active.q;
}

}  // namespace

const char* QpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kNotConvex: return "not_convex";
    case QpStatus::kIterationLimit: return "iteration_limit";
  }
  return "unknown";
}

QpSolution SolveQp(const QpProblem& p, double tol) {
  const auto n = static_cast<int>(p.H.rows());
  const auto m = static_cast<int>(p.C.rows());
  if (n < 1 || n > kQpMaxVars || p.H.cols() != n || p.g.size() != n || m > kQpMaxRows || (m > 0 && p.C.cols() != n) ||
      p.d.size() != m) {
    throw std::invalid_argument("SolveQp: inconsistent or oversized problem");
  }
  QpSolution s;
  s.lambda = QpRowVector::Zero(m);
  const Eigen::LLT<QpMatrix> llt(p.H);
  if (llt.info() != Eigen::Success || !(llt.matrixL().toDenseMatrix().diagonal().minCoeff() > 0)) {
    s.status = QpStatus::kNotConvex;
    s.x = QpVector::Zero(n);
    return s;
  }
  // J0 = L⁻ᵀ: J0ᵀ H J0 = I.
  const QpMatrix j0 = llt.matrixU().solve(QpMatrix::Identity(n, n));
  s.x = llt.solve(-p.g);  // the unconstrained minimum
  ActiveSet active;
  for (;;) {
    const int add = MostViolated(p, s.x, active, tol);
    if (add < 0) {
      Finish(active, QpStatus::kOptimal, &s);
      return s;
    }
    const QpVector normal = p.C.row(add).transpose();
    const double metric = (j0.transpose() * normal).squaredNorm();  // n⁺ᵀH⁻¹n⁺
    double u_add = 0.0;
    for (;;) {
      if (++s.iterations > kQpMaxIterations || active.q == kQpMaxVars) {
        Finish(active, QpStatus::kIterationLimit, &s);
        return s;
      }
      const Step step = StepFor(p, j0, active, normal);
      // Partial step: the first active multiplier to reach zero.
      double t1 = kInf;
      int drop = -1;
      for (int i = 0; i < active.q; ++i) {
        if (step.r(i) > 1e-14 * (1.0 + step.r.cwiseAbs().maxCoeff())) {
          const double ratio = active.u[static_cast<size_t>(i)] / step.r(i);
          if (ratio < t1) {
            t1 = ratio;
            drop = i;
          }
        }
      }
      // Full step: the added row becomes tight (none when its normal is in the span of
      // the active normals: z = 0).
      const double curvature = step.z.dot(normal);
      const double t2 = curvature > 1e-12 * metric ? -Slack(p, s.x, add) / curvature : kInf;
      const double t = std::min(t1, t2);
      if (t == kInf) {  // the violated row's normal is a nonnegative combination of the active ones
        Finish(active, QpStatus::kInfeasible, &s);
        return s;
      }
      if (t2 < kInf) s.x += t * step.z;
      for (int i = 0; i < active.q; ++i) active.u[static_cast<size_t>(i)] -= t * step.r(i);
      u_add += t;
      if (t2 <= t1) {
        active.Add(add, u_add);
        break;
      }
      active.Drop(drop);
    }
  }
}

}  // namespace testbed::math
