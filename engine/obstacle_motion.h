// Prescribed motion of an obstacle's centre (spec "Obstacle motions"): one evaluation per
// motion struct of obstacle_config.h.
#pragma once

#include <Eigen/Core>

#include "scene/obstacle_config.h"

namespace testbed::engine {

// Centre position (m) and velocity (m/s) at time t (s) ≥ 0.
struct MotionPoint {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

MotionPoint EvaluateMotion(const scene::MotionConfig& motion, double t);

inline Eigen::Vector2d ObstaclePosition(const scene::MotionConfig& motion, double t) {
  return EvaluateMotion(motion, t).position;
}
inline Eigen::Vector2d ObstacleVelocity(const scene::MotionConfig& motion, double t) {
  return EvaluateMotion(motion, t).velocity;
}

// Where the motion starts (m): its `start` as written (exactly: a circle's evaluated
// start differs in the last bits), or a timed path's position at t = 0.
Eigen::Vector2d MotionStart(const scene::MotionConfig& motion);

MotionPoint Evaluate(const scene::FixedMotion& m, double t);
MotionPoint Evaluate(const scene::ConstantVelocityMotion& m, double t);
MotionPoint Evaluate(const scene::ConstantAccelerationMotion& m, double t);
MotionPoint Evaluate(const scene::CircularMotion& m, double t);
MotionPoint Evaluate(const scene::WaypointsMotion& m, double t);
MotionPoint Evaluate(const scene::TimedWaypointsMotion& m, double t);

}  // namespace testbed::engine
