#include "controllers/cbf_barrier.h"

#include <cmath>

namespace testbed::controllers {

RobotDisc RobotDiscOf(const RobotGeometry& g) {
  return {BodyCentreInAxleFrame(g).x(), std::hypot(0.5 * g.body_length, 0.5 * g.body_width)};
}

DiscMotion DiscMotionAt(const StateVector& s, double wheelbase, double offset) {
  const double theta = s[kTheta], v = s[kV], phi = s[kPhi];
  const Eigen::Vector2d e(std::cos(theta), std::sin(theta));  // heading
  const Eigen::Vector2d n(-e.y(), e.x());                     // its left normal
  const double tan_phi = std::tan(phi);
  const double sec2_phi = 1.0 + tan_phi * tan_phi;
  const double theta_dot = v * tan_phi / wheelbase;
  // p = (x, y) + ℓ·e;  ṗ = v·e + ℓ·θ̇·n;  θ̈ = (a·tan φ + v·sec²φ·ω)/L;
  // p̈ = a·e + v·θ̇·n + ℓ·θ̈·n − ℓ·θ̇²·e.
  DiscMotion m;
  m.p = s.head<2>() + offset * e;
  m.p_dot = v * e + offset * theta_dot * n;
  m.G.col(0) = e + (offset * tan_phi / wheelbase) * n;
  m.G.col(1) = (offset * v * sec2_phi / wheelbase) * n;
  m.drift = v * theta_dot * n - offset * theta_dot * theta_dot * e;
  return m;
}

std::optional<BarrierRow> ObstacleBarrierRow(const DiscMotion& robot, const Eigen::Vector2d& centre,
                                             const Eigen::Vector2d& velocity, const BarrierParameters& p) {
  const Eigen::Vector2d r = robot.p - centre;
  const double dist = r.norm();
  if (!(dist > 0.0)) return std::nullopt;
  const Eigen::Vector2d r_hat = r / dist;
  const Eigen::Vector2d r_dot = robot.p_dot - velocity;
  BarrierRow row;
  row.h = dist - p.distance;
  row.h_dot = r_hat.dot(r_dot);
  // ḧ = r̂·r̈ + (‖ṙ‖² − (r̂·ṙ)²)/‖r‖ with r̈ = G·u + drift − a_o, and −r̂·a_o ≥ −ā.
  const double tangential = (r_dot.squaredNorm() - row.h_dot * row.h_dot) / dist;
  const double free_part = r_hat.dot(robot.drift) - p.accel_bound + tangential;
  row.normal = robot.G.transpose() * r_hat;
  row.bound = -(free_part + (p.k1 + p.k2) * row.h_dot + p.k1 * p.k2 * row.h);
  return row;
}

}  // namespace testbed::controllers
