#include "engine/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace testbed::engine {

using controllers::InputVector;
using controllers::StateVector;


const char* LimitName(Limit limit) {
  static constexpr const char* kNames[kLimitCount] = {"a", "omega", "v", "phi"};
  return kNames[static_cast<int>(limit)];
}

const char* LimitUnit(Limit limit) {
  static constexpr const char* kUnits[kLimitCount] = {"m/s^2", "rad/s", "m/s", "rad"};
  return kUnits[static_cast<int>(limit)];
}

MetricsAccumulator::MetricsAccumulator(const scene::Scene& scene)
    : scene_(scene), hit_(scene.obstacles.size(), false) {
  m_.min_clearance = std::numeric_limits<double>::infinity();
  const scene::RobotConfig& r = scene.robot;
  m_.limits[static_cast<int>(Limit::kAccel)].limit = r.max_accel;
  m_.limits[static_cast<int>(Limit::kSteerRate)].limit = r.max_steer_rate;
  m_.limits[static_cast<int>(Limit::kSpeed)].limit = r.max_speed;
  m_.limits[static_cast<int>(Limit::kSteer)].limit = r.max_steer;
  if (scene.plant == scene::PlantType::kDynamic) {
    m_.limits[static_cast<int>(Limit::kSteer)].tolerance = kDynamicSteerTolerance;
  }
  if (controllers::HasFilter(scene.controller.safety_filter)) {
    m_.filter.emplace();
    m_.filter->min_barrier = std::numeric_limits<double>::infinity();
  }
  if (scene::HasSensing(scene.sensing)) m_.sensing.emplace();
}

std::optional<size_t> RunMetrics::LawIndex(std::string_view name) const {
  for (size_t i = 0; i < law_columns.size() && i < law_values.size(); ++i) {
    if (law_columns[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<double> RunMetrics::LawValue(std::string_view name) const {
  const std::optional<size_t> i = LawIndex(name);
  return i ? std::optional<double>(law_values[*i]) : std::nullopt;
}

void MetricsAccumulator::OnControl(const InputVector& u, bool saturated, bool warm_solve) {
  ++m_.control_steps;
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

void MetricsAccumulator::OnFilter(double t, const controllers::FilterStep& step) {
  if (!step.present || !m_.filter) return;
  FilterMetrics& f = *m_.filter;
  if (step.active_obstacle_rows > 0) ++f.barrier_active_steps;
  if (step.input_bound_active) ++f.input_bound_active_steps;
  if (step.limit_active) ++f.limit_active_steps;
  if (step.max_slack > 0.0) ++f.slack_steps;
  f.max_slack = std::max(f.max_slack, step.max_slack);
  if (step.min_barrier < f.min_barrier) {
    f.min_barrier = step.min_barrier;
    f.min_barrier_time = t;
  }
  if (step.failed) ++f.failures;
}

void MetricsAccumulator::OnState(double t, const StateVector& s, const InputVector& applied) {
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

  // The state at t = 0 counts with the first control step, each later one with the
  // control step whose input led to it.
  const long control_step = std::max(m_.control_steps - 1, 0L);
  const std::array<double, kLimitCount> values = {
      std::abs(applied[controllers::kAccel]), std::abs(applied[controllers::kSteerRate]),
      std::abs(s[controllers::kV]), std::abs(s[controllers::kPhi])};
  // A hair of slack besides the tolerance: rounding in the limit's own arithmetic.
  constexpr double kSlack = 1e-12;
  bool within = true;
  for (int i = 0; i < kLimitCount; ++i) {
    LimitRecord& record = m_.limits[i];
    if (values[i] <= record.limit + record.tolerance + kSlack) continue;
    within = false;
    record.worst = std::max(record.worst, values[i]);
    if (!record.first_time) record.first_time = t;
    if (limit_broken_in_[i] != control_step) ++record.control_steps;
    limit_broken_in_[i] = control_step;
  }
  if (within) return;
  m_.admissible = false;
  if (broken_in_ != control_step) ++m_.inadmissible_control_steps;
  broken_in_ = control_step;
}

void MetricsAccumulator::OnContact(double t, const PlantContact& contact) {
  if (hit_[contact.obstacle]) return;
  hit_[contact.obstacle] = true;
  m_.collision = true;
  m_.collisions.push_back({t, scene_.obstacles[contact.obstacle].name, contact});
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

void MetricsAccumulator::OnSensing(const StateVector& s, const std::vector<Eigen::Vector2d>& centres,
                                   const std::vector<Eigen::Vector2d>& velocities, const SensingSample& shown) {
  if (!m_.sensing) return;
  SensingMetrics& m = *m_.sensing;
  for (MeasurementStatus status : shown.taken) {
    ++m.measurements;
    if (status == MeasurementStatus::kDropped) ++m.dropped;
    if (status == MeasurementStatus::kOutOfRange) ++m.out_of_range;
    if (status == MeasurementStatus::kOutOfView) ++m.out_of_view;
  }
  for (size_t i = 0; i < shown.obstacles.size(); ++i) {
    const ShownObstacle& o = shown.obstacles[i];
    if (!o.present) {
      ++m.absent_pairs;
      continue;
    }
    ++m.shown_pairs;
    if (!o.fresh) ++m.held_pairs;
    const double dp = (o.centre - centres[i]).norm();
    const double dv = (o.velocity - velocities[i]).norm();
    position_error_sq_ += dp * dp;
    velocity_error_sq_ += dv * dv;
    m.position_error_max = std::max(m.position_error_max, dp);
    m.velocity_error_max = std::max(m.velocity_error_max, dv);
  }
  StateVector e = shown.state - s;
  e[controllers::kTheta] = std::remainder(e[controllers::kTheta], 2.0 * std::numbers::pi);
  state_error_sq_ += e.cwiseAbs2();
  m.state_error_max = m.state_error_max.cwiseMax(e.cwiseAbs());
}

RunMetrics MetricsAccumulator::Finish(std::vector<controllers::DiagnosticColumn> law_columns,
                                      std::vector<double> law_values) {
  m_.law_columns = std::move(law_columns);
  m_.law_values = std::move(law_values);
  if (m_.sensing) {
    SensingMetrics& m = *m_.sensing;
    if (m.shown_pairs > 0) {
      m.position_error_rms = std::sqrt(position_error_sq_ / static_cast<double>(m.shown_pairs));
      m.velocity_error_rms = std::sqrt(velocity_error_sq_ / static_cast<double>(m.shown_pairs));
    }
    if (m_.control_steps > 0) m.state_error_rms = (state_error_sq_ / static_cast<double>(m_.control_steps)).cwiseSqrt();
  }
  m_.settle_time = inside_since_;
  return m_;
}

}  // namespace testbed::engine
