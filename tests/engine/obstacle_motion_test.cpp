// Obstacle motions against their closed forms; velocities are the derivatives of the
// positions.
#include "engine/obstacle_motion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace testbed::engine {
namespace {

void ExpectVelocityIsDerivative(const MotionConfig& m, double t) {
  const double h = 1e-6;
  const Eigen::Vector2d fd = (ObstaclePosition(m, t + h) - ObstaclePosition(m, t - h)) / (2 * h);
  EXPECT_TRUE((ObstacleVelocity(m, t) - fd).norm() < 1e-6) << "t=" << t;
}

TEST(ObstacleMotion, Fixed) {
  MotionConfig m;
  m.start = {4.5, 5};
  EXPECT_EQ(ObstaclePosition(m, 7.0), Eigen::Vector2d(4.5, 5));
  EXPECT_EQ(ObstacleVelocity(m, 7.0), Eigen::Vector2d::Zero());
}

TEST(ObstacleMotion, ConstantVelocityAndAcceleration) {
  MotionConfig m;
  m.type = MotionType::kConstantAcceleration;
  m.start = {-1, 1};
  m.velocity = {0.1, 0.1};
  m.acceleration = {0.3, -0.2};
  EXPECT_TRUE(ObstaclePosition(m, 2.0).isApprox(Eigen::Vector2d(-1 + 0.2 + 0.6, 1 + 0.2 - 0.4)));
  ExpectVelocityIsDerivative(m, 1.3);
  m.type = MotionType::kConstantVelocity;
  EXPECT_TRUE(ObstaclePosition(m, 2.0).isApprox(Eigen::Vector2d(-0.8, 1.2)));
}

TEST(ObstacleMotion, CircularWithAngularAcceleration) {
  MotionConfig m;
  m.type = MotionType::kCircular;
  m.centre = {-3, 1.5};
  m.start = {-3, 2};
  m.angular_rate = 2.0;
  m.angular_acceleration = 0.5;
  const double t = 1.7;
  const double angle = std::numbers::pi / 2 + 2.0 * t + 0.25 * t * t;
  EXPECT_TRUE(ObstaclePosition(m, t).isApprox(
      Eigen::Vector2d(-3 + 0.5 * std::cos(angle), 1.5 + 0.5 * std::sin(angle)), 1e-12));
  EXPECT_NEAR((ObstaclePosition(m, 3.3) - m.centre).norm(), 0.5, 1e-12);
  ExpectVelocityIsDerivative(m, t);
}

TEST(ObstacleMotion, WaypointsAtConstantSpeed) {
  MotionConfig m;
  m.type = MotionType::kWaypoints;
  m.start = {0, 0};
  m.waypoints = {{2, 0}, {2, 2}};
  m.speed = 1.0;
  EXPECT_TRUE(ObstaclePosition(m, 1.0).isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(ObstaclePosition(m, 3.0).isApprox(Eigen::Vector2d(2, 1)));
  EXPECT_EQ(ObstacleVelocity(m, 3.0), Eigen::Vector2d(0, 1));
  EXPECT_EQ(ObstaclePosition(m, 10.0), Eigen::Vector2d(2, 2));  // stops at the end
  EXPECT_EQ(ObstacleVelocity(m, 10.0), Eigen::Vector2d::Zero());
  m.loop = true;  // path length 4 + 2√2, back to the start
  const double lap = 4 + 2 * std::sqrt(2.0);
  EXPECT_TRUE(ObstaclePosition(m, lap + 1.0).isApprox(Eigen::Vector2d(1, 0), 1e-9));
}

}  // namespace
}  // namespace testbed::engine
