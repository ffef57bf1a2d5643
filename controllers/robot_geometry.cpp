#include "controllers/robot_geometry.h"

#include <cmath>

namespace testbed::controllers {

Eigen::Vector3d BodyCentreInAxleFrame(const RobotGeometry& g) {
  return {0.5 * g.body_length - g.body_rear_overhang, 0, 0.5 * g.body_height};
}

std::array<Eigen::Vector3d, kWheelCount> WheelCentresInAxleFrame(const RobotGeometry& g) {
  const double h = 0.5 * g.track;
  return {Eigen::Vector3d(g.wheelbase, h, 0), Eigen::Vector3d(g.wheelbase, -h, 0), Eigen::Vector3d(0, h, 0),
          Eigen::Vector3d(0, -h, 0)};
}

Eigen::Vector2d AckermannAngles(double phi, double wheelbase, double track) {
  const double s = std::sin(phi), c = std::cos(phi), h = 0.5 * track;
  return {std::atan2(wheelbase * s, wheelbase * c - h * s),
          std::atan2(wheelbase * s, wheelbase * c + h * s)};
}

double BicycleAngle(const Eigen::Vector2d& wheel_angles, double wheelbase, double track) {
  const double h = 0.5 * track;
  const double sl = std::sin(wheel_angles[0]), cl = std::cos(wheel_angles[0]);
  const double sr = std::sin(wheel_angles[1]), cr = std::cos(wheel_angles[1]);
  const double from_left = std::atan2(wheelbase * sl, wheelbase * cl + h * sl);
  const double from_right = std::atan2(wheelbase * sr, wheelbase * cr - h * sr);
  return 0.5 * (from_left + from_right);
}

RobotBodyPoses UprightBodyPoses(const RobotGeometry& g, double x, double y, double theta, double phi) {
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d axle(x, y, g.wheel_radius);
  RobotBodyPoses poses;
  poses.chassis.position = axle + yaw * BodyCentreInAxleFrame(g);
  poses.chassis.orientation = yaw;
  const Eigen::Vector2d steer = AckermannAngles(phi, g.wheelbase, g.track);
  const std::array<Eigen::Vector3d, kWheelCount> centres = WheelCentresInAxleFrame(g);
  for (int i = 0; i < kWheelCount; ++i) {
    const auto w = static_cast<size_t>(i);
    poses.wheels[w].position = axle + yaw * centres[w];
    const double delta = i < 2 ? steer[i] : 0.0;
    poses.wheels[w].orientation = yaw * Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitZ());
  }
  return poses;
}

}  // namespace testbed::controllers
