// Metrics of a run (spec "Metrics of a run", paper Tables 1–4), accumulated step by
// step: collisions, clearance, reach and settle times, path length, input size and
// variation, admissibility, Riccati failures, numerical trouble.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "controllers/bicycle_model.h"
#include "engine/plant.h"
#include "engine/scene.h"

namespace testbed::engine {

struct CollisionEvent {
  double time = 0.0;        // first contact with this obstacle (s)
  int obstacle = 0;         // index into Scene::obstacles
  std::string name;         // obstacle name
  // From plants that detect contacts themselves (the dynamic plant); empty otherwise.
  std::optional<PlantContact> contact;  // robot part, point (m), normal impulse (N·s)
};

struct RunMetrics {
  bool collision = false;
  std::vector<CollisionEvent> collisions;   // first contact per obstacle, in time order
  double min_clearance = 0.0;               // m; +inf without obstacles
  double min_clearance_time = 0.0;          // s
  std::optional<double> reach_time;         // first t with ρ < tolerance (s)
  std::optional<double> settle_time;        // ρ < tolerance from here to the end (s)
  double path_length = 0.0;                 // m
  double final_error = 0.0;                 // ρ at the end (m)
  double max_abs_a = 0.0;                   // max |a| commanded (m/s²)
  double max_abs_omega = 0.0;               // max |ω| commanded (rad/s)
  double total_variation_a = 0.0;           // Σ|a_k − a_{k−1}| over control steps (m/s²)
  double total_variation_omega = 0.0;       // Σ|ω_k − ω_{k−1}| over control steps (rad/s)
  bool admissible = true;                   // inputs and states stayed within limits
  long inadmissible_steps = 0;              // physics steps breaking a limit
  long riccati_failures = 0;                // control steps without a stabilising solution
  long control_steps = 0;
  long warm_solves = 0;                     // control steps solved by the warm path
  long saturated_steps = 0;                 // control steps where saturation clipped u
  std::optional<std::string> numerical_failure;  // e.g. "non-finite state at t=3.2 s"
  double max_tilt = 0.0;                    // chassis tilt from vertical (rad); 0 kinematic
  double max_tilt_time = 0.0;               // s
  double simulated_time = 0.0;              // s actually simulated
  bool stopped_early = false;               // collision stop or numerical failure
};

// Feeds RunMetrics from the simulation loop; finish() completes the derived metrics.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const Scene& scene);

  void OnControl(const controllers::InputVector& commanded, bool saturated, bool riccati_failed,
                 bool warm_solve);
  // After each physics step (and once at t = 0 with u = 0 before any step).
  void OnState(double t, const controllers::StateVector& s, const controllers::InputVector& applied);
  void OnContact(double t, int obstacle);
  void OnContact(double t, const PlantContact& contact);
  // True once every obstacle has had its first contact: later contacts change nothing.
  bool AllObstaclesHit() const { return m_.collisions.size() == hit_.size(); }
  void OnClearance(double t, double clearance);
  void OnNumericalFailure(double t, const std::string& what);
  void OnCollisionStop() { m_.stopped_early = true; }
  void OnTilt(double t, double tilt) {
    if (tilt > m_.max_tilt) {
      m_.max_tilt = tilt;
      m_.max_tilt_time = t;
    }
  }

  RunMetrics Finish();

 private:
  const Scene& scene_;
  RunMetrics m_;
  std::optional<Eigen::Vector2d> last_xy_;
  std::optional<controllers::InputVector> last_u_;
  std::optional<double> inside_since_;      // settle candidate
  std::vector<bool> hit_;
};

}  // namespace testbed::engine
