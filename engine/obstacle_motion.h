// Prescribed motion of an obstacle's centre (spec "Obstacle motions"): fixed, constant
// velocity, constant acceleration, circular with angular acceleration, waypoints.
#pragma once

#include <Eigen/Core>

#include "engine/scene.h"

namespace testbed::engine {

// Centre position (m) at time t (s) ≥ 0.
Eigen::Vector2d ObstaclePosition(const MotionConfig& motion, double t);

// Centre velocity (m/s) at time t (s) ≥ 0.
Eigen::Vector2d ObstacleVelocity(const MotionConfig& motion, double t);

}  // namespace testbed::engine
