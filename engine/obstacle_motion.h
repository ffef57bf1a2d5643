// Prescribed motion of an obstacle's centre (spec "Obstacle motions"): one evaluation per
// motion struct of obstacle_config.h.
#pragma once

#include <Eigen/Core>

#include "engine/obstacle_config.h"

namespace testbed::engine {

// Centre position (m) and velocity (m/s) at time t (s) ≥ 0.
struct MotionPoint {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

MotionPoint EvaluateMotion(const MotionConfig& motion, double t);

inline Eigen::Vector2d ObstaclePosition(const MotionConfig& motion, double t) {
  return EvaluateMotion(motion, t).position;
}
inline Eigen::Vector2d ObstacleVelocity(const MotionConfig& motion, double t) {
  return EvaluateMotion(motion, t).velocity;
}

// Where the motion starts (m): its `start` as written (exactly: a circle's evaluated
// start differs in the last bits), or a timed path's position at t = 0.
Eigen::Vector2d MotionStart(const MotionConfig& motion);

MotionPoint Evaluate(const FixedMotion& m, double t);
MotionPoint Evaluate(const ConstantVelocityMotion& m, double t);
MotionPoint Evaluate(const ConstantAccelerationMotion& m, double t);
MotionPoint Evaluate(const CircularMotion& m, double t);
MotionPoint Evaluate(const WaypointsMotion& m, double t);
MotionPoint Evaluate(const TimedWaypointsMotion& m, double t);

}  // namespace testbed::engine
