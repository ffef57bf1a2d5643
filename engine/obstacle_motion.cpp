#include "engine/obstacle_motion.h"

#include <cmath>

namespace testbed::engine {
namespace {

struct PathPoint {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

// Polyline start → waypoints (→ start again when looping) at constant speed; the
// obstacle stops at the last point of a non-looping path.
PathPoint AlongWaypoints(const MotionConfig& m, double t) {
  std::vector<Eigen::Vector2d> pts{m.start};
  pts.insert(pts.end(), m.waypoints.begin(), m.waypoints.end());
  if (m.loop) pts.push_back(m.start);

  double total = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) total += (pts[i] - pts[i - 1]).norm();
  double s = m.speed * t;
  if (total <= 0.0) return {m.start, Eigen::Vector2d::Zero()};
  if (m.loop) s = std::fmod(s, total);
  if (!m.loop && s >= total) return {pts.back(), Eigen::Vector2d::Zero()};

  for (size_t i = 1; i < pts.size(); ++i) {
    const Eigen::Vector2d seg = pts[i] - pts[i - 1];
    const double len = seg.norm();
    if (len <= 0.0) continue;
    if (s <= len) return {pts[i - 1] + seg * (s / len), seg * (m.speed / len)};
    s -= len;
  }
  return {pts.back(), Eigen::Vector2d::Zero()};
}

PathPoint Evaluate(const MotionConfig& m, double t) {
  switch (m.type) {
    case MotionType::kFixed:
      return {m.start, Eigen::Vector2d::Zero()};
    case MotionType::kConstantVelocity:
      return {m.start + m.velocity * t, m.velocity};
    case MotionType::kConstantAcceleration:
      return {m.start + m.velocity * t + 0.5 * m.acceleration * t * t,
              m.velocity + m.acceleration * t};
    case MotionType::kCircular: {
      const Eigen::Vector2d r0 = m.start - m.centre;
      const double radius = r0.norm();
      const double angle = std::atan2(r0.y(), r0.x()) + m.angular_rate * t +
                           0.5 * m.angular_acceleration * t * t;
      const double rate = m.angular_rate + m.angular_acceleration * t;
      const Eigen::Vector2d radial(std::cos(angle), std::sin(angle));
      const Eigen::Vector2d tangent(-std::sin(angle), std::cos(angle));
      return {m.centre + radius * radial, radius * rate * tangent};
    }
    case MotionType::kWaypoints:
      return AlongWaypoints(m, t);
  }
  return {m.start, Eigen::Vector2d::Zero()};
}

}  // namespace

Eigen::Vector2d ObstaclePosition(const MotionConfig& motion, double t) {
  return Evaluate(motion, t).position;
}

Eigen::Vector2d ObstacleVelocity(const MotionConfig& motion, double t) {
  return Evaluate(motion, t).velocity;
}

}  // namespace testbed::engine
