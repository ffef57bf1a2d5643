// What the renderer draws at one instant: poses of the robot and its wheels, obstacles,
// goal and trails. Built from a run's samples; the renderer never reaches into the
// physics or the controller.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "engine/scene.h"

namespace testbed::render {

struct BodyInstance {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // centre (m)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct WorldSnapshot {
  double time = 0.0;                  // s
  BodyInstance chassis;               // centre of the body box
  BodyInstance wheels[4];             // FL, FR, RL, RR centres
  std::vector<BodyInstance> obstacles;  // one per scene obstacle, centre
  std::vector<Eigen::Vector2d> trail;   // rear-axle path so far (m)
  std::vector<std::vector<Eigen::Vector2d>> obstacle_trails;  // centre paths so far (m)
};

// The snapshot of an upright robot whose rear-axle midpoint is at (x, y) with heading θ and
// bicycle steering φ (front wheels at their Ackermann angles), from the robot geometry.
WorldSnapshot UprightSnapshot(const engine::RobotConfig& robot, double x, double y, double theta,
                              double phi);

}  // namespace testbed::render
