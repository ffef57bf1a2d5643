#include "engine/obstacle_motion.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace testbed::engine {

MotionPoint EvaluateMotion(const scene::MotionConfig& motion, double t) {
  return std::visit([t](const auto& m) { return Evaluate(m, t); }, motion);
}

Eigen::Vector2d MotionStart(const scene::MotionConfig& motion) {
  return std::visit(
      [](const auto& m) -> Eigen::Vector2d {
        if constexpr (requires { m.start; }) {
          return m.start;
        } else {
          return Evaluate(m, 0.0).position;
        }
      },
      motion);
}

MotionPoint Evaluate(const scene::FixedMotion& m, double) { return {m.start, Eigen::Vector2d::Zero()}; }

MotionPoint Evaluate(const scene::ConstantVelocityMotion& m, double t) {
  return {m.start + m.velocity * t, m.velocity};
}

MotionPoint Evaluate(const scene::ConstantAccelerationMotion& m, double t) {
  return {m.start + m.velocity * t + 0.5 * m.acceleration * t * t, m.velocity + m.acceleration * t};
}

MotionPoint Evaluate(const scene::CircularMotion& m, double t) {
  const Eigen::Vector2d r0 = m.start - m.centre;
  const double radius = r0.norm();
  const double angle =
      std::atan2(r0.y(), r0.x()) + m.angular_rate * t + 0.5 * m.angular_acceleration * t * t;
  const double rate = m.angular_rate + m.angular_acceleration * t;
  const Eigen::Vector2d radial(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d tangent(-std::sin(angle), std::cos(angle));
  return {m.centre + radius * radial, radius * rate * tangent};
}

// Polyline start → waypoints (→ start again when looping) at constant speed; the
// obstacle stops at the last point of a non-looping path.
MotionPoint Evaluate(const scene::WaypointsMotion& m, double t) {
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

// Linear between the timed points; at the first point before its time and at the last
// after it, at rest. At a point's own time the segment that starts there applies.
MotionPoint Evaluate(const scene::TimedWaypointsMotion& m, double t) {
  const std::vector<Eigen::Vector3d>& w = m.waypoints;
  if (w.empty()) return {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  if (t < w.front()[0]) return {w.front().tail<2>(), Eigen::Vector2d::Zero()};
  if (t >= w.back()[0]) return {w.back().tail<2>(), Eigen::Vector2d::Zero()};
  // The last point at or before t.
  const auto after = std::upper_bound(w.begin(), w.end(), t,
                                      [](double time, const Eigen::Vector3d& p) { return time < p[0]; });
  const Eigen::Vector3d& a = *(after - 1);
  const Eigen::Vector3d& b = *after;
  const Eigen::Vector2d velocity = (b.tail<2>() - a.tail<2>()) / (b[0] - a[0]);
  return {a.tail<2>() + velocity * (t - a[0]), velocity};
}

}  // namespace testbed::engine
