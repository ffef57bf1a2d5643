// What the renderer draws at one instant: poses of the robot's bodies and the obstacles,
// goal and trails. Built from a run's samples; the renderer never reaches into the
// physics or the controller.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "controllers/robot_geometry.h"
#include "scene/robot_config.h"

namespace testbed::render {

struct WorldSnapshot {
  double time = 0.0;                              // s
  double speed = 0.0;                             // robot's v (m/s); < 0 driving backwards
  controllers::RobotBodyPoses robot;              // body box and wheel centres
  std::vector<controllers::BodyPose> obstacles;   // one per scene obstacle, centre
  std::vector<bool> touching;                     // per obstacle: footprints overlapping (drawn red)
  std::vector<Eigen::Vector2d> trail;             // rear-axle path so far (m)
  std::vector<std::vector<Eigen::Vector2d>> obstacle_trails;  // centre paths so far (m)
  // Per obstacle, the centre the controller was last shown (m) with a sensing block
  // (drawn as a ghost outline); none when it was not shown, and empty without sensing.
  std::vector<std::optional<Eigen::Vector2d>> ghosts;
};

// The snapshot of an upright robot whose rear-axle midpoint is at (x, y) (m) with heading
// θ and bicycle steering φ (rad), front wheels at their Ackermann angles.
WorldSnapshot UprightSnapshot(const scene::RobotConfig& robot, double x, double y, double theta,
                              double phi);

}  // namespace testbed::render
