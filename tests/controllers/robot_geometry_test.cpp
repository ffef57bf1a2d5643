// The robot's geometry: Ackermann angles (their inverse, the inner wheel turning more, the
// axes meeting at the bicycle's turning centre), where the body box and wheels sit, and
// an upright pose that puts them there.
#include "controllers/robot_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace testbed::controllers {
namespace {

TEST(Ackermann, RoundTripsAndTurnsTheInnerWheelMore) {
  const double L = 0.5, W = 0.4;
  for (double phi : {-0.6, -0.3, -1e-4, 0.0, 1e-4, 0.2, 0.6}) {
    const Eigen::Vector2d lr = AckermannAngles(phi, L, W);
    EXPECT_NEAR(BicycleAngle(lr, L, W), phi, 1e-14) << phi;
    // The inner wheel (left in a left turn, right in a right turn) turns more.
    if (phi > 0) {
      EXPECT_GT(std::abs(lr[0]), std::abs(lr[1]));
    } else if (phi < 0) {
      EXPECT_LT(std::abs(lr[0]), std::abs(lr[1]));
    }
  }
}

TEST(Ackermann, WheelAxesMeetOnTheRearAxleAtTheBicycleTurningCentre) {
  const double L = 0.5, W = 0.4, phi = 0.35;
  const Eigen::Vector2d lr = AckermannAngles(phi, L, W);
  const double R = L / std::tan(phi);  // centre (0, R) in the rear-axle frame
  // A front wheel at (L, ±W/2) steered by δ points at the centre when tan δ = L / (R ∓ W/2).
  EXPECT_NEAR(std::tan(lr[0]), L / (R - W / 2), 1e-12);
  EXPECT_NEAR(std::tan(lr[1]), L / (R + W / 2), 1e-12);
}

TEST(RobotGeometry, BodyAndWheelsSitOnTheAxleFrame) {
  RobotGeometry g;
  g.body_length = 0.8;
  g.body_rear_overhang = 0.15;
  g.body_height = 0.3;
  EXPECT_EQ(BodyCentreInAxleFrame(g), Eigen::Vector3d(0.25, 0, 0.15));
  const auto wheels = WheelCentresInAxleFrame(g);
  EXPECT_EQ(wheels[0], Eigen::Vector3d(g.wheelbase, 0.2, 0));   // front left
  EXPECT_EQ(wheels[1], Eigen::Vector3d(g.wheelbase, -0.2, 0));  // front right
  EXPECT_EQ(wheels[2], Eigen::Vector3d(0, 0.2, 0));             // rear left
  EXPECT_EQ(wheels[3], Eigen::Vector3d(0, -0.2, 0));            // rear right
}

TEST(RobotGeometry, UprightPosesTurnWithTheHeadingAndSteerTheFrontWheels) {
  const RobotGeometry g;
  const double theta = std::numbers::pi / 2, phi = 0.3;
  const RobotBodyPoses p = UprightBodyPoses(g, 1.0, 2.0, theta, phi);
  // Heading +y: the body centre lies ahead along y, at wheel height + half the body.
  EXPECT_TRUE(p.chassis.position.isApprox(Eigen::Vector3d(1.0, 2.0 + 0.25, g.wheel_radius + 0.1), 1e-12));
  EXPECT_TRUE(p.wheels[2].position.isApprox(Eigen::Vector3d(1.0 - 0.2, 2.0, g.wheel_radius), 1e-12));
  const Eigen::Vector2d steer = AckermannAngles(phi, g.wheelbase, g.track);
  EXPECT_NEAR(p.wheels[0].orientation.angularDistance(
                  Eigen::Quaterniond(Eigen::AngleAxisd(theta + steer[0], Eigen::Vector3d::UnitZ()))),
              0.0, 1e-12);
  EXPECT_NEAR(p.wheels[3].orientation.angularDistance(p.chassis.orientation), 0.0, 1e-12);
}

}  // namespace
}  // namespace testbed::controllers
