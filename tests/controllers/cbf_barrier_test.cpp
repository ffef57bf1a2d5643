// The barrier's defining properties: the disc covers the body box, p̈ = G·u + drift is the
// disc centre's true acceleration, and the row normal·u − bound is ḧ + (k1 + k2)·ḣ + k1·k2·h
// of the true motion (for a fixed obstacle and ā = 0), h and ḣ the true gap and its rate.
#include "controllers/cbf_barrier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace testbed::controllers {
namespace {

constexpr double kL = 0.5;

RobotGeometry Robot() { return RobotGeometry{}; }

// The state after time h under input u (classic RK4, fine steps).
StateVector Advance(StateVector s, const InputVector& u, double h) {
  const int n = 100;
  const double dt = h / n;
  for (int i = 0; i < n; ++i) {
    const StateVector k1 = BicycleDynamics(s, u, kL);
    const StateVector k2 = BicycleDynamics(s + 0.5 * dt * k1, u, kL);
    const StateVector k3 = BicycleDynamics(s + 0.5 * dt * k2, u, kL);
    const StateVector k4 = BicycleDynamics(s + dt * k3, u, kL);
    s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return s;
}

StateVector RandomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-3, 3), ang(-3, 3), v(-2, 2), phi(-0.5, 0.5);
  StateVector s;
  s << pos(rng), pos(rng), ang(rng), v(rng), phi(rng);
  return s;
}

TEST(RobotDisc, CoversTheBodyBox) {
  const RobotGeometry g = Robot();
  const RobotDisc d = RobotDiscOf(g);
  EXPECT_DOUBLE_EQ(d.offset, 0.5 * g.body_length - g.body_rear_overhang);
  for (const double along : {-g.body_rear_overhang, g.body_length - g.body_rear_overhang}) {
    for (const double across : {-0.5 * g.body_width, 0.5 * g.body_width}) {
      EXPECT_LE(std::hypot(along - d.offset, across), d.radius + 1e-12);
    }
  }
}

TEST(FootprintDiscRadius, BoundsABoxByItsCorners) {
  ObstacleFootprint box;
  box.kind = ObstacleFootprint::Kind::kBox;
  box.half_extents = {0.3, 0.4};
  EXPECT_DOUBLE_EQ(FootprintDiscRadius(box), 0.5);
  ObstacleFootprint disc;
  disc.radius = 0.7;
  EXPECT_DOUBLE_EQ(FootprintDiscRadius(disc), 0.7);
}

TEST(DiscMotion, AccelerationIsAffineInBothInputsAndExact) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> in(-3, 3);
  const double offset = RobotDiscOf(Robot()).offset;
  for (int trial = 0; trial < 50; ++trial) {
    const StateVector s = RandomState(rng);
    const InputVector u(in(rng), in(rng));
    const DiscMotion m = DiscMotionAt(s, kL, offset);
    const double h = 1e-4;
    const Eigen::Vector2d p_plus = DiscMotionAt(Advance(s, u, h), kL, offset).p;
    const Eigen::Vector2d p_minus = DiscMotionAt(Advance(s, u, -h), kL, offset).p;
    const Eigen::Vector2d p_ddot = (p_plus - 2 * m.p + p_minus) / (h * h);
    const Eigen::Vector2d p_dot = (p_plus - p_minus) / (2 * h);
    EXPECT_LT((m.p_dot - p_dot).norm(), 1e-6);
    EXPECT_LT((m.G * u + m.drift - p_ddot).norm(), 1e-4) << "trial " << trial;
  }
}

TEST(DiscMotion, SteeringReachesTheDiscWhenMoving) {
  StateVector s = StateVector::Zero();
  s[kV] = 1.0;
  const DiscMotion m = DiscMotionAt(s, kL, RobotDiscOf(Robot()).offset);
  EXPECT_GT(m.G.col(1).norm(), 0.1);  // ω moves p̈ sideways
  s[kV] = 0.0;
  EXPECT_EQ(DiscMotionAt(s, kL, 0.25).G.col(1).norm(), 0.0);  // at rest only braking acts
}

TEST(ObstacleBarrierRow, IsTheSecondOrderConditionOfTheTrueGap) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> in(-3, 3);
  const double offset = RobotDiscOf(Robot()).offset;
  const BarrierParameters p{0.8, 1.5, 2.5, 0.0};
  const Eigen::Vector2d centre(4.0, -1.0);
  auto gap = [&](const StateVector& s) { return (DiscMotionAt(s, kL, offset).p - centre).norm() - p.distance; };
  for (int trial = 0; trial < 50; ++trial) {
    const StateVector s = RandomState(rng);
    const InputVector u(in(rng), in(rng));
    const std::optional<BarrierRow> row =
        ObstacleBarrierRow(DiscMotionAt(s, kL, offset), centre, Eigen::Vector2d::Zero(), p);
    ASSERT_TRUE(row);
    const double h = 1e-4;
    const double g0 = gap(s), gp = gap(Advance(s, u, h)), gm = gap(Advance(s, u, -h));
    EXPECT_NEAR(row->h, g0, 1e-12);
    EXPECT_NEAR(row->h_dot, (gp - gm) / (2 * h), 1e-6);
    const double psi2 = (gp - 2 * g0 + gm) / (h * h) + (p.k1 + p.k2) * row->h_dot + p.k1 * p.k2 * row->h;
    EXPECT_NEAR(row->normal.dot(u) - row->bound, psi2, 1e-4) << "trial " << trial;
  }
}

TEST(ObstacleBarrierRow, AllowsForTheWorstObstacleAcceleration) {
  StateVector s = StateVector::Zero();
  s[kV] = 1.0;
  const DiscMotion m = DiscMotionAt(s, kL, 0.25);
  const Eigen::Vector2d centre(3, 0.5), velocity(-0.5, 0.2);
  const BarrierRow calm = *ObstacleBarrierRow(m, centre, velocity, {0.7, 2, 2, 0.0});
  const BarrierRow rough = *ObstacleBarrierRow(m, centre, velocity, {0.7, 2, 2, 1.5});
  EXPECT_DOUBLE_EQ(rough.bound - calm.bound, 1.5);  // the row asks ā more of r̂·p̈
  EXPECT_EQ(rough.normal, calm.normal);
}

TEST(ObstacleBarrierRow, NoDirectionWhenTheCentresCoincide) {
  const DiscMotion m = DiscMotionAt(StateVector::Zero(), kL, 0.25);
  EXPECT_FALSE(ObstacleBarrierRow(m, m.p, Eigen::Vector2d::Zero(), {0.7, 2, 2, 0}));
}

}  // namespace
}  // namespace testbed::controllers
