// Q(e) of each cost variant against the spec's formulas, the regularisation, and the
// qualitative APF behaviour (weights grow near the goal and away from the obstacle).
#include "controllers/cost_shaping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace testbed::controllers {
namespace {

const Eigen::Vector2d kGoal(3, 1);

const QDiagonal kBase(50, 50, 1, 1, 30);

StateVector ErrorAt(const Eigen::Vector2d& xy) {
  return StateVector(xy.x() - kGoal.x(), xy.y() - kGoal.y(), 0.2, 0.5, 0.1);
}

ShapingInput At(const Eigen::Vector2d& xy, std::optional<Eigen::Vector2d> ob,
                const StateVector& e, double epsilon = 1e-3) {
  return {kBase, epsilon, e, xy, ob};
}
ShapingInput At(const Eigen::Vector2d& xy, std::optional<Eigen::Vector2d> ob) {
  return At(xy, ob, ErrorAt(xy));
}

TEST(CostShaping, EachCostHasItsNameAndDefaults) {
  EXPECT_EQ(CostName(CostConfig{PpfCost{}}), "ppf");
  EXPECT_EQ(CostName(CostConfig{Mohammadi2016Cost{}}), "mohammadi2016");
  EXPECT_EQ(CostName(CostConfig{Rostami2018Cost{}}), "rostami2018");
  EXPECT_EQ(CostName(CostConfig{NoCost{}}), "none");
  EXPECT_EQ(CostName(CostConfig{}), "ppf");  // the default cost
  EXPECT_EQ(Mohammadi2016Cost{}.w, 1000.0);  // the paper's quoted weight
  EXPECT_EQ(PpfCost{}.w, 1.0);
}

TEST(CostShaping, NoneIsTheBaseWeights) {
  const Eigen::Vector2d xy(0, 0);
  EXPECT_EQ(ShapedQDiagonal(NoCost{}, At(xy, Eigen::Vector2d(1, 1))), kBase);
}

TEST(CostShaping, PpfMatchesSpecFormula) {
  PpfCost p;
  p.w = 2.0;
  p.s = 0.5;
  p.r_ob = 0.3;
  const Eigen::Vector2d xy(-1, 2), ob(0.5, 1.5);
  const StateVector e = ErrorAt(xy);
  const double ex2 = e[0] * e[0], ey2 = e[1] * e[1];
  const double d2 = (xy - ob).squaredNorm();
  const double ppf_inv = (p.r_ob + p.s * d2) / (p.w * (ex2 + ey2));
  const QDiagonal q = ShapedQDiagonal(p, At(xy, ob));
  EXPECT_DOUBLE_EQ(q[0], kBase[0] + ppf_inv / ex2);
  EXPECT_DOUBLE_EQ(q[1], kBase[1] + ppf_inv / ey2);
  EXPECT_EQ(q.tail<3>(), kBase.tail<3>());  // state order: θ, v, φ (not the paper's typo)
}

TEST(CostShaping, RegularisationBoundsWeightsAtTheGoal) {
  const PpfCost p;
  const Eigen::Vector2d ob(0, 0);
  const double epsilon = 1e-3;
  const QDiagonal q = ShapedQDiagonal(p, At(kGoal, ob, ErrorAt(kGoal), epsilon));
  const double d2 = (kGoal - ob).squaredNorm();
  const double expected = kBase[0] + (p.r_ob + p.s * d2) / epsilon / epsilon;
  EXPECT_TRUE(std::isfinite(q[0]));
  EXPECT_DOUBLE_EQ(q[0], expected);
}

TEST(CostShaping, PpfWeightGrowsTowardGoalAndAwayFromObstacle) {
  const Eigen::Vector2d xy(0, 0);
  const StateVector e = ErrorAt(xy);
  auto qx = [&](const Eigen::Vector2d& robot, const Eigen::Vector2d& ob, const StateVector& err) {
    return ShapedQDiagonal(PpfCost{}, At(robot, ob, err))[0];
  };
  // Same error, obstacle farther away: larger weight (PPF⁻¹ grows with d²).
  EXPECT_GT(qx(xy, Eigen::Vector2d(0, 3), e), qx(xy, Eigen::Vector2d(0, 1), e));
  // Same obstacle distance, robot twice as close to the goal along the same ray.
  const StateVector e_half = 0.5 * e;
  EXPECT_GT(qx(xy, Eigen::Vector2d(0, 1), e_half), qx(xy, Eigen::Vector2d(0, 1), e));
}

TEST(CostShaping, Mohammadi2016MatchesSpecFormula) {
  const Mohammadi2016Cost p;
  const Eigen::Vector2d xy(-1, 2), ob(0.5, 1.5);
  const StateVector e = ErrorAt(xy);
  const double obs = 1000.0 * (e[0] * e[0] + e[1] * e[1]) / (p.r_ob + (xy - ob).norm());
  const QDiagonal q = ShapedQDiagonal(p, At(xy, ob));
  EXPECT_DOUBLE_EQ(q[0], obs / (e[0] * e[0]));
  EXPECT_DOUBLE_EQ(q[1], obs / (e[1] * e[1]));
  EXPECT_EQ(q.tail<3>(), Eigen::Vector3d(1, 1, 1));
}

TEST(CostShaping, Rostami2018MatchesSpecFormula) {
  const Rostami2018Cost p;
  const Eigen::Vector2d xy(-1, 2), ob(0.5, 1.5);
  const StateVector e = ErrorAt(xy);
  const double r_at = std::hypot(e[0], e[1]), r_rep = (xy - ob).norm();
  const double obs = 5 * r_at * r_at / (r_rep * r_rep + 0.1) + r_at / (r_rep * r_rep + 0.1);
  const QDiagonal q = ShapedQDiagonal(p, At(xy, ob));
  EXPECT_NEAR(q[0], obs / (e[0] * e[0]), 1e-12 * q[0]);
  EXPECT_NEAR(q[1], obs / (e[1] * e[1]), 1e-12 * q[1]);
  EXPECT_EQ(q.tail<3>(), Eigen::Vector3d(1, 1, 1));
}

TEST(CostShaping, WithoutObstaclesEveryCostIsTheBase) {
  const Eigen::Vector2d xy(0, 0);
  for (const CostConfig& c : {CostConfig{PpfCost{}}, CostConfig{Mohammadi2016Cost{}},
                              CostConfig{Rostami2018Cost{}}}) {
    EXPECT_EQ(ShapedQDiagonal(c, At(xy, std::nullopt)), kBase) << CostName(c);
  }
}

}  // namespace
}  // namespace testbed::controllers
