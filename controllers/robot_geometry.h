// The robot's geometry, in one place for the plants, the collision world, the renderer
// and the controllers: its dimensions, where the body box and the wheels sit, the front
// wheels' Ackermann angles, and body poses (the dynamic plant's, or drawn upright).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace testbed::controllers {

// The robot's size (scene::GeometryOf gives it from a scene's robot).
struct RobotGeometry {
  double wheelbase = 0.5;           // L, rear to front axle (m)
  double track = 0.4;               // between left and right wheels (m)
  double wheel_radius = 0.08;       // m
  double body_length = 0.7;         // along the heading (m)
  double body_width = 0.45;         // m
  double body_height = 0.2;         // m; the box's bottom is at wheel-centre height
  double body_rear_overhang = 0.1;  // rear face behind the rear axle (m)
};

// Wheel order everywhere: front left, front right, rear left, rear right.
inline constexpr int kWheelCount = 4;

// The axle frame: origin at the rear-axle midpoint at wheel-centre height, x forward, z up.
// The body box's centre there: (length/2 − rear_overhang, 0, height/2) (m).
Eigen::Vector3d BodyCentreInAxleFrame(const RobotGeometry& g);
// The wheel centres there: (L, ±track/2, 0) front, (0, ±track/2, 0) rear (m).
std::array<Eigen::Vector3d, kWheelCount> WheelCentresInAxleFrame(const RobotGeometry& g);

// Steering angles (rad) of the left and right front wheels for the bicycle angle φ (rad):
// both wheel axes pass through the turning centre on the rear-axle line (Ackermann).
Eigen::Vector2d AckermannAngles(double phi, double wheelbase, double track);

// The bicycle-equivalent angle (rad) of measured wheel angles (left, right): the mean of
// the angle each wheel implies by inverting AckermannAngles.
double BicycleAngle(const Eigen::Vector2d& wheel_angles, double wheelbase, double track);

// Pose of one body: centre (m) and orientation, world frame.
struct BodyPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

// The robot's bodies: the body box and the wheels (FL, FR, RL, RR).
struct RobotBodyPoses {
  BodyPose chassis;  // centre of the body box
  std::array<BodyPose, kWheelCount> wheels;
};

// The bodies of an upright robot whose rear-axle midpoint is at (x, y) (m) with heading θ
// and bicycle steering φ (rad), the front wheels at their Ackermann angles.
RobotBodyPoses UprightBodyPoses(const RobotGeometry& g, double x, double y, double theta, double phi);

}  // namespace testbed::controllers
