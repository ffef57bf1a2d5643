// Obstacle motions against their closed forms; velocities are the derivatives of the
// positions; a timed path passes each point at its time.
#include "engine/obstacle_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace testbed::engine {
namespace {

void ExpectVelocityIsDerivative(const scene::MotionConfig& m, double t) {
  const double h = 1e-6;
  const Eigen::Vector2d fd = (ObstaclePosition(m, t + h) - ObstaclePosition(m, t - h)) / (2 * h);
  EXPECT_TRUE((ObstacleVelocity(m, t) - fd).norm() < 1e-6) << "t=" << t;
}

TEST(ObstacleMotion, Fixed) {
  const scene::MotionConfig m = scene::FixedMotion{{4.5, 5}};
  EXPECT_EQ(ObstaclePosition(m, 7.0), Eigen::Vector2d(4.5, 5));
  EXPECT_EQ(ObstacleVelocity(m, 7.0), Eigen::Vector2d::Zero());
  EXPECT_EQ(MotionStart(m), Eigen::Vector2d(4.5, 5));
  EXPECT_EQ(scene::MotionName(m), "fixed");
}

TEST(ObstacleMotion, ConstantVelocityAndAcceleration) {
  const scene::MotionConfig a = scene::ConstantAccelerationMotion{{-1, 1}, {0.1, 0.1}, {0.3, -0.2}};
  EXPECT_TRUE(ObstaclePosition(a, 2.0).isApprox(Eigen::Vector2d(-1 + 0.2 + 0.6, 1 + 0.2 - 0.4)));
  ExpectVelocityIsDerivative(a, 1.3);
  const scene::MotionConfig v = scene::ConstantVelocityMotion{{-1, 1}, {0.1, 0.1}};
  EXPECT_TRUE(ObstaclePosition(v, 2.0).isApprox(Eigen::Vector2d(-0.8, 1.2)));
  EXPECT_EQ(ObstacleVelocity(v, 5.0), Eigen::Vector2d(0.1, 0.1));
}

TEST(ObstacleMotion, CircularWithAngularAcceleration) {
  const scene::CircularMotion c{{-3, 2}, {-3, 1.5}, 2.0, 0.5};
  const scene::MotionConfig m = c;
  const double t = 1.7;
  const double angle = std::numbers::pi / 2 + 2.0 * t + 0.25 * t * t;
  EXPECT_TRUE(ObstaclePosition(m, t).isApprox(
      Eigen::Vector2d(-3 + 0.5 * std::cos(angle), 1.5 + 0.5 * std::sin(angle)), 1e-12));
  EXPECT_NEAR((ObstaclePosition(m, 3.3) - c.centre).norm(), 0.5, 1e-12);
  ExpectVelocityIsDerivative(m, t);
  EXPECT_EQ(MotionStart(m), c.start);  // as written, not as evaluated
}

TEST(ObstacleMotion, WaypointsAtConstantSpeed) {
  scene::WaypointsMotion w{{0, 0}, {{2, 0}, {2, 2}}, 1.0, false};
  EXPECT_TRUE(ObstaclePosition(w, 1.0).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(ObstaclePosition(w, 3.0).isApprox(Eigen::Vector2d(2, 1)));
  EXPECT_EQ(ObstacleVelocity(w, 3.0), Eigen::Vector2d(0, 1));
  EXPECT_EQ(ObstaclePosition(w, 10.0), Eigen::Vector2d(2, 2));  // stops at the end
  EXPECT_EQ(ObstacleVelocity(w, 10.0), Eigen::Vector2d::Zero());
  w.loop = true;  // path length 4 + 2√2, back to the start
  const double lap = 4 + 2 * std::sqrt(2.0);
  EXPECT_TRUE(ObstaclePosition(w, lap + 1.0).isApprox(Eigen::Vector2d(1, 0), 1e-9));
}

TEST(ObstacleMotion, TimedWaypointsAreLinearBetweenTheirTimes) {
  const scene::MotionConfig m = scene::TimedWaypointsMotion{{{1.0, 0, 0}, {3.0, 2, 0}, {4.0, 2, 3}}};
  // Before the first time: at the first point, at rest.
  EXPECT_EQ(ObstaclePosition(m, 0.0), Eigen::Vector2d(0, 0));
  EXPECT_EQ(ObstacleVelocity(m, 0.5), Eigen::Vector2d::Zero());
  EXPECT_EQ(MotionStart(m), Eigen::Vector2d(0, 0));
  // Each point at its time, linear in between.
  EXPECT_TRUE(ObstaclePosition(m, 1.0).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(ObstaclePosition(m, 2.0).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(ObstaclePosition(m, 3.0).isApprox(Eigen::Vector2d(2, 0)));
  EXPECT_TRUE(ObstaclePosition(m, 3.5).isApprox(Eigen::Vector2d(2, 1.5)));
  EXPECT_TRUE(ObstacleVelocity(m, 2.0).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(ObstacleVelocity(m, 3.5).isApprox(Eigen::Vector2d(0, 3)));
  ExpectVelocityIsDerivative(m, 2.2);
  ExpectVelocityIsDerivative(m, 3.7);
  // After the last: at the last point, at rest.
  EXPECT_EQ(ObstaclePosition(m, 9.0), Eigen::Vector2d(2, 3));
  EXPECT_EQ(ObstacleVelocity(m, 4.0), Eigen::Vector2d::Zero());
  // Continuous at every interior time.
  for (const double t : {3.0}) {
    EXPECT_LT((ObstaclePosition(m, t - 1e-9) - ObstaclePosition(m, t + 1e-9)).norm(), 1e-8);
  }
}

TEST(ObstacleMotion, OneTimedPointStandsStill) {
  const scene::MotionConfig m = scene::TimedWaypointsMotion{{{2.0, 1, -1}}};
  for (const double t : {0.0, 2.0, 5.0}) {
    EXPECT_EQ(ObstaclePosition(m, t), Eigen::Vector2d(1, -1));
    EXPECT_EQ(ObstacleVelocity(m, t), Eigen::Vector2d::Zero());
  }
}

}  // namespace
}  // namespace testbed::engine
