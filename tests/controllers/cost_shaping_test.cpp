// Q(e) of each cost variant against the spec's formulas, the regularisation, and the
// qualitative APF behaviour (weights grow near the goal and away from the obstacle).
#include "controllers/cost_shaping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace testbed::controllers {
namespace {

const Eigen::Vector2d kGoal(3, 1);

StateVector ErrorAt(const Eigen::Vector2d& xy) {
  return StateVector(xy.x() - kGoal.x(), xy.y() - kGoal.y(), 0.2, 0.5, 0.1);
}

TEST(CostShaping, NamesRoundTrip) {
  for (CostVariant v : {CostVariant::kPpf, CostVariant::kMohammadi2016,
                        CostVariant::kRostami2018, CostVariant::kNone}) {
    EXPECT_EQ(CostVariantFromString(ToString(v)), v);
  }
  EXPECT_FALSE(CostVariantFromString("PPF").has_value());
  EXPECT_EQ(DefaultCostParams(CostVariant::kMohammadi2016).w, 1000.0);
  EXPECT_EQ(DefaultCostParams(CostVariant::kPpf).w, 1.0);
}

TEST(CostShaping, NoneIsTheBaseWeights) {
  const CostParams p;
  const Eigen::Vector2d xy(0, 0);
  EXPECT_EQ(ShapedQDiagonal(CostVariant::kNone, p, ErrorAt(xy), xy, Eigen::Vector2d(1, 1)),
            p.q_base);
}

TEST(CostShaping, PpfMatchesSpecFormula) {
  CostParams p;
  p.w = 2.0;
  p.s = 0.5;
  p.r_ob = 0.3;
  const Eigen::Vector2d xy(-1, 2), ob(0.5, 1.5);
  const StateVector e = ErrorAt(xy);
  const double ex2 = e[0] * e[0], ey2 = e[1] * e[1];
  const double d2 = (xy - ob).squaredNorm();
  const double ppf_inv = (p.r_ob + p.s * d2) / (p.w * (ex2 + ey2));
  const auto q = ShapedQDiagonal(CostVariant::kPpf, p, e, xy, ob);
  EXPECT_DOUBLE_EQ(q[0], p.q_base[0] + ppf_inv / ex2);
  EXPECT_DOUBLE_EQ(q[1], p.q_base[1] + ppf_inv / ey2);
  EXPECT_EQ(q.tail<3>(), p.q_base.tail<3>());  // state order: θ, v, φ (not the paper's typo)
}

TEST(CostShaping, RegularisationBoundsWeightsAtTheGoal) {
  const CostParams p;
  const Eigen::Vector2d ob(0, 0);
  const auto q = ShapedQDiagonal(CostVariant::kPpf, p, ErrorAt(kGoal), kGoal, ob);
  const double d2 = (kGoal - ob).squaredNorm();
  const double expected = p.q_base[0] + (p.r_ob + p.s * d2) / p.epsilon / p.epsilon;
  EXPECT_TRUE(std::isfinite(q[0]));
  EXPECT_DOUBLE_EQ(q[0], expected);
}

TEST(CostShaping, PpfWeightGrowsTowardGoalAndAwayFromObstacle) {
  const CostParams p;
  const Eigen::Vector2d xy(0, 0);
  const StateVector e = ErrorAt(xy);
  auto qx = [&](const Eigen::Vector2d& robot, const Eigen::Vector2d& ob, const StateVector& err) {
    return ShapedQDiagonal(CostVariant::kPpf, p, err, robot, ob)[0];
  };
  // Same error, obstacle farther away: larger weight (PPF⁻¹ grows with d²).
  EXPECT_GT(qx(xy, Eigen::Vector2d(0, 3), e), qx(xy, Eigen::Vector2d(0, 1), e));
  // Same obstacle distance, robot twice as close to the goal along the same ray.
  const StateVector e_half = 0.5 * e;
  EXPECT_GT(qx(xy, Eigen::Vector2d(0, 1), e_half), qx(xy, Eigen::Vector2d(0, 1), e));
}

TEST(CostShaping, Mohammadi2016MatchesSpecFormula) {
  const CostParams p = DefaultCostParams(CostVariant::kMohammadi2016);
  const Eigen::Vector2d xy(-1, 2), ob(0.5, 1.5);
  const StateVector e = ErrorAt(xy);
  const double obs = 1000.0 * (e[0] * e[0] + e[1] * e[1]) / (p.r_ob + (xy - ob).norm());
  const auto q = ShapedQDiagonal(CostVariant::kMohammadi2016, p, e, xy, ob);
  EXPECT_DOUBLE_EQ(q[0], obs / (e[0] * e[0]));
  EXPECT_DOUBLE_EQ(q[1], obs / (e[1] * e[1]));
  EXPECT_EQ(q.tail<3>(), Eigen::Vector3d(1, 1, 1));
}

TEST(CostShaping, Rostami2018MatchesSpecFormula) {
  const CostParams p;
  const Eigen::Vector2d xy(-1, 2), ob(0.5, 1.5);
  const StateVector e = ErrorAt(xy);
  const double r_at = std::hypot(e[0], e[1]), r_rep = (xy - ob).norm();
  const double obs = 5 * r_at * r_at / (r_rep * r_rep + 0.1) + r_at / (r_rep * r_rep + 0.1);
  const auto q = ShapedQDiagonal(CostVariant::kRostami2018, p, e, xy, ob);
  EXPECT_NEAR(q[0], obs / (e[0] * e[0]), 1e-12 * q[0]);
  EXPECT_NEAR(q[1], obs / (e[1] * e[1]), 1e-12 * q[1]);
  EXPECT_EQ(q.tail<3>(), Eigen::Vector3d(1, 1, 1));
}

TEST(CostShaping, WithoutObstaclesEveryVariantIsTheBase) {
  const CostParams p;
  const Eigen::Vector2d xy(0, 0);
  for (CostVariant v : {CostVariant::kPpf, CostVariant::kMohammadi2016, CostVariant::kRostami2018}) {
    EXPECT_EQ(ShapedQDiagonal(v, p, ErrorAt(xy), xy, std::nullopt), p.q_base);
  }
}

}  // namespace
}  // namespace testbed::controllers
