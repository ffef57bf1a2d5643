#include "engine/metrics.h"

#include <cmath>
#include <limits>

namespace testbed::engine {

using controllers::InputVector;
using controllers::StateVector;

MetricsAccumulator::MetricsAccumulator(const Scene& scene)
    : scene_(scene), hit_(scene.obstacles.size(), false) {
  m_.min_clearance = std::numeric_limits<double>::infinity();
}

void MetricsAccumulator::OnControl(const InputVector& u, bool saturated, bool riccati_failed,
                                   bool warm_solve) {
  ++m_.control_steps;
  if (riccati_failed) ++m_.riccati_failures;
  if (warm_solve) ++m_.warm_solves;
  if (saturated) ++m_.saturated_steps;
  m_.max_abs_a = std::max(m_.max_abs_a, std::abs(u[controllers::kAccel]));
  m_.max_abs_omega = std::max(m_.max_abs_omega, std::abs(u[controllers::kSteerRate]));
  if (last_u_) {
    m_.total_variation_a += std::abs(u[controllers::kAccel] - (*last_u_)[controllers::kAccel]);
    m_.total_variation_omega += std::abs(u[controllers::kSteerRate] - (*last_u_)[controllers::kSteerRate]);
  }
  last_u_ = u;
}

void MetricsAccumulator::OnState(double t, const StateVector& s, const InputVector& applied) {
  const RobotConfig& r = scene_.robot;
  const Eigen::Vector2d xy = s.head<2>();
  if (last_xy_) m_.path_length += (xy - *last_xy_).norm();
  last_xy_ = xy;

  const double rho = (xy - scene_.goal.position).norm();
  m_.final_error = rho;
  m_.simulated_time = t;
  if (rho < scene_.goal.tolerance) {
    if (!m_.reach_time) m_.reach_time = t;
    if (!inside_since_) inside_since_ = t;
  } else {
    inside_since_.reset();
  }

  // A hair of slack: the plant clamps φ to exactly φ_max.
  constexpr double kSlack = 1e-12;
  const bool within = std::abs(s[controllers::kV]) <= r.max_speed + kSlack &&
                      std::abs(s[controllers::kPhi]) <= r.max_steer + kSlack &&
                      std::abs(applied[controllers::kAccel]) <= r.max_accel + kSlack &&
                      std::abs(applied[controllers::kSteerRate]) <= r.max_steer_rate + kSlack;
  if (!within) {
    m_.admissible = false;
    ++m_.inadmissible_steps;
  }
}

void MetricsAccumulator::OnContact(double t, int obstacle) {
  if (hit_[obstacle]) return;
  hit_[obstacle] = true;
  m_.collision = true;
  m_.collisions.push_back({t, obstacle, scene_.obstacles[obstacle].name, std::nullopt});
}

void MetricsAccumulator::OnContact(double t, const PlantContact& contact) {
  if (hit_[contact.obstacle]) return;
  OnContact(t, contact.obstacle);
  m_.collisions.back().contact = contact;
}

void MetricsAccumulator::OnClearance(double t, double clearance) {
  if (clearance < m_.min_clearance) {
    m_.min_clearance = clearance;
    m_.min_clearance_time = t;
  }
}

void MetricsAccumulator::OnNumericalFailure(double t, const std::string& what) {
  if (!m_.numerical_failure) m_.numerical_failure = what + " at t=" + std::to_string(t) + " s";
  m_.stopped_early = true;
}

RunMetrics MetricsAccumulator::Finish() {
  m_.settle_time = inside_since_;
  return m_;
}

}  // namespace testbed::engine
