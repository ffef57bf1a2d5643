#include "controllers/pure_pursuit_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace testbed::controllers {
namespace {

// When a disc at p (relative, m) moving at w (relative, m/s) first comes within R (m).
double ContactTime(const Eigen::Vector2d& p, const Eigen::Vector2d& w, double R) {
  const double c = p.squaredNorm() - R * R;
  if (c <= 0.0) return 0.0;
  const double a = w.squaredNorm();
  const double b = p.dot(w);
  const double disc = b * b - a * c;
  if (b >= 0.0 || a == 0.0 || disc < 0.0) return std::numeric_limits<double>::infinity();
  return (-b - std::sqrt(disc)) / a;
}

}  // namespace

double TimeToCollision(const Observation& obs, double margin) {
  const double theta = obs.state[kTheta];
  const Eigen::Vector2d heading(std::cos(theta), std::sin(theta));
  const RobotGeometry& g = obs.robot;
  const Eigen::Vector2d centre = obs.state.head<2>() + (g.body_length / 2 - g.body_rear_overhang) * heading;
  const double radius = 0.5 * std::hypot(g.body_length, g.body_width);
  const Eigen::Vector2d velocity = obs.state[kV] * heading;
  double least = std::numeric_limits<double>::infinity();
  for (const ObstacleObservation& ob : obs.obstacles) {
    const double R = radius + FootprintDiscRadius(ob.footprint) + margin;
    least = std::min(least, ContactTime(ob.centre - centre, ob.velocity - velocity, R));
  }
  return least;
}

PurePursuitController::PurePursuitController(const ControllerConfig& config, double wheelbase,
                                             std::optional<config::ValidationProof> proof)
    : config_(CheckedLaw<PurePursuitConfig>(config, wheelbase, proof, "PurePursuitController")) {}

std::unique_ptr<ControllerState> PurePursuitController::MakeState() const {
  return std::make_unique<PurePursuitState>();
}

const LawDiagnostics& PurePursuitController::Diagnostics() const {
  using K = DiagnosticColumn::Kind;
  static const LawDiagnostics diagnostics{{{"ttc", K::kNumber, {}}, {"braking", K::kFlag, {}}},
                                          {{"braking_steps", K::kCount, {}}}};
  return diagnostics;
}

std::vector<double> PurePursuitController::RunValues(const ControllerState& state) const {
  return {static_cast<double>(static_cast<const PurePursuitState&>(state).braking_steps)};
}

ControlOutput PurePursuitController::DoCompute(const Observation& obs, ControllerState* state) const {
  const PurePursuitConfig& c = config_;
  const double dx = obs.goal.x() - obs.state[kX], dy = obs.goal.y() - obs.state[kY];
  const double distance = std::hypot(dx, dy);
  const double alpha = std::remainder(std::atan2(dy, dx) - obs.state[kTheta], 2.0 * std::numbers::pi);
  const double reach = std::max(distance, c.lookahead);
  const double phi_target = std::clamp(std::atan(2.0 * obs.robot.wheelbase * std::sin(alpha) / reach),
                                       -obs.limits.max_steer, obs.limits.max_steer);
  const double ttc = TimeToCollision(obs, c.margin);
  const bool braking = ttc < c.ttc_brake;
  double v_target = distance < obs.goal_tolerance ? 0.0 : c.cruise_speed * std::min(1.0, distance / c.slow_radius);
  if (braking) v_target = 0.0;
  ControlOutput out;
  out.u[kAccel] = std::clamp(c.speed_gain * (v_target - obs.state[kV]), -obs.limits.max_accel, obs.limits.max_accel);
  out.u[kSteerRate] = std::clamp(c.steer_gain * (phi_target - obs.state[kPhi]), -obs.limits.max_steer_rate,
                                 obs.limits.max_steer_rate);
  out.step_values = {ttc, braking ? 1.0 : 0.0};
  if (braking) ++static_cast<PurePursuitState*>(state)->braking_steps;
  return out;
}

}  // namespace testbed::controllers
