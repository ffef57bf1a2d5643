#include "render/world_snapshot.h"

#include "engine/dynamic_plant.h"

namespace testbed::render {

WorldSnapshot UprightSnapshot(const engine::RobotConfig& r, double x, double y, double theta,
                              double phi) {
  WorldSnapshot w;
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d axle(x, y, r.wheel_radius);
  const auto at = [&](double fx, double fy, double fz) {
    return Eigen::Vector3d(axle + yaw * Eigen::Vector3d(fx, fy, fz));
  };
  w.chassis.position = at(0.5 * r.body.length - r.body.rear_overhang, 0, 0.5 * r.body.height);
  w.chassis.orientation = yaw;
  const Eigen::Vector2d steer = engine::AckermannAngles(phi, r.wheelbase, r.track);
  const double h = 0.5 * r.track;
  const double fx[4] = {r.wheelbase, r.wheelbase, 0, 0}, fy[4] = {h, -h, h, -h};
  for (int i = 0; i < 4; ++i) {
    w.wheels[i].position = at(fx[i], fy[i], 0);
    const double delta = i < 2 ? steer[i] : 0.0;
    w.wheels[i].orientation = yaw * Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitZ());
  }
  return w;
}

}  // namespace testbed::render
