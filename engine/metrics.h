// Metrics of a run (spec "Metrics of a run", paper Tables 1–4), accumulated step by
// step: collisions, clearance, reach and settle times, path length, input size and
// variation, admissibility, numerical trouble, and the law's own run values.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/controller.h"
#include "engine/plant.h"
#include "engine/sensing_sample.h"
#include "scene/scene.h"

namespace testbed::engine {

struct CollisionEvent {
  double time = 0.0;        // first contact with this obstacle (s)
  std::string name;         // obstacle name
  PlantContact contact;     // obstacle index, robot part, point (m), impulse (N·s) if any
};

// One limit of admissibility over a run. A control step breaks it when any physics step
// in it does (the applied input, or the state after the step, beyond limit + tolerance).
struct LimitRecord {
  double limit = 0.0;                // the bound on |value| (unit of the quantity)
  double tolerance = 0.0;            // how far past it still counts as within (same unit)
  long control_steps = 0;            // control steps that broke it
  double worst = 0.0;                // largest |value| while broken; 0 when never broken
  std::optional<double> first_time;  // when it was first broken (s)
};

// The measured steering angle's tolerance on the dynamic plant (rad): Bullet's joint limit
// is soft, so the angle passes the end-stop by about 1e-6 rad under load, which says
// nothing about the controller. 1e-3 rad (0.06°) leaves room for harder pushes against the
// stop while staying far below any steering that matters (max_steer is 0.6 rad). Every
// other limit, and φ on the kinematic plant (which clamps φ to exactly φ_max), has
// tolerance 0.
inline constexpr double kDynamicSteerTolerance = 1e-3;

// The limits in a fixed order: a (m/s²), ω (rad/s), v (m/s), φ (rad).
enum class Limit { kAccel, kSteerRate, kSpeed, kSteer };
inline constexpr int kLimitCount = 4;
const char* LimitName(Limit limit);  // "a", "omega", "v", "phi"
const char* LimitUnit(Limit limit);  // "m/s^2", "rad/s", "m/s", "rad"

// What the safety filter did over a run (only with one): steps are control steps.
struct FilterMetrics {
  long barrier_active_steps = 0;      // an obstacle barrier row was active
  long input_bound_active_steps = 0;  // |a| = max_accel or |ω| = max_steer_rate held u
  long limit_active_steps = 0;        // a speed or steering-angle row held u
  long slack_steps = 0;               // an obstacle row needed its slack
  double max_slack = 0.0;             // the largest slack (m/s²)
  double min_barrier = 0.0;           // smallest barrier h at a control step (m); +inf without obstacles
  double min_barrier_time = 0.0;      // s
  long failures = 0;                  // steps the filter could not solve (QP unsolved, state not finite)
};

// What the sensing model did over a run (only with a `sensing` block). Errors compare
// what the controller was shown at a control step with the truth at that step, so latency
// and held measurements count in them; pairs are (control step, obstacle).
struct SensingMetrics {
  long measurements = 0;       // obstacle measurements attempted (sensing steps × obstacles)
  long dropped = 0;            // lost to dropout
  long out_of_range = 0;       // centre beyond `range`
  long out_of_view = 0;        // centre outside the field of view
  long shown_pairs = 0;        // pairs in the observation
  long held_pairs = 0;         // of those, shown from an older measurement (dropped since)
  long absent_pairs = 0;       // pairs not in the observation
  double position_error_rms = 0.0;  // |shown − true centre| over shown pairs (m); 0 (null in JSON) without any
  double position_error_max = 0.0;  // m
  double velocity_error_rms = 0.0;  // |shown − true velocity| (m/s)
  double velocity_error_max = 0.0;  // m/s
  controllers::StateVector state_error_rms = controllers::StateVector::Zero();  // per component, θ wrapped
  controllers::StateVector state_error_max = controllers::StateVector::Zero();  // (m, m, rad, m/s, rad)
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
  long inadmissible_control_steps = 0;      // control steps breaking any limit
  std::array<LimitRecord, kLimitCount> limits;  // by Limit
  long control_steps = 0;
  long warm_solves = 0;                     // control steps solved by the warm path
  long saturated_steps = 0;                 // control steps where saturation clipped u
  std::optional<std::string> numerical_failure;  // e.g. "non-finite state at t=3.2 s"
  double max_tilt = 0.0;                    // chassis tilt from vertical (rad); 0 kinematic
  double max_tilt_time = 0.0;               // s
  double simulated_time = 0.0;              // s actually simulated
  bool stopped_early = false;               // collision stop, numerical failure, or ended by its driver
  std::optional<FilterMetrics> filter;      // with a safety filter
  std::optional<SensingMetrics> sensing;    // with a sensing block
  // The nominal law's run values (e.g. SDRE's riccati_failures), as it declares them.
  std::vector<controllers::DiagnosticColumn> law_columns;
  std::vector<double> law_values;
  // The index in law_columns/law_values of the law's run value `name`, and its value, if
  // the law declares one.
  std::optional<size_t> LawIndex(std::string_view name) const;
  std::optional<double> LawValue(std::string_view name) const;
};

// Feeds RunMetrics from the simulation loop; finish() completes the derived metrics.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const scene::Scene& scene);

  void OnControl(const controllers::InputVector& commanded, bool saturated, bool warm_solve);
  // After each physics step (and once at t = 0 with u = 0 before any step).
  void OnState(double t, const controllers::StateVector& s, const controllers::InputVector& applied);
  void OnFilter(double t, const controllers::FilterStep& step);
  // At each control step with a sensing block: the true state, centres (m) and
  // velocities (m/s), and what was shown.
  void OnSensing(const controllers::StateVector& s, const std::vector<Eigen::Vector2d>& centres,
                 const std::vector<Eigen::Vector2d>& velocities, const SensingSample& shown);
  void OnContact(double t, const PlantContact& contact);
  // True once every obstacle has had its first contact: later contacts change nothing.
  bool AllObstaclesHit() const { return m_.collisions.size() == hit_.size(); }
  void OnClearance(double t, double clearance);
  void OnNumericalFailure(double t, const std::string& what);
  void OnCollisionStop() { m_.stopped_early = true; }
  // The run was ended before its duration by its driver (Simulation::Finish mid-run).
  void OnEndedEarly() { m_.stopped_early = true; }
  void OnTilt(double t, double tilt) {
    if (tilt > m_.max_tilt) {
      m_.max_tilt = tilt;
      m_.max_tilt_time = t;
    }
  }

  // The metrics so far: those Finish derives (final_error, settle_time, ...) not yet set.
  const RunMetrics& SoFar() const { return m_; }
  // The run's metrics, with the law's run values after its last control step.
  RunMetrics Finish(std::vector<controllers::DiagnosticColumn> law_columns = {}, std::vector<double> law_values = {});

 private:
  const scene::Scene& scene_;
  RunMetrics m_;
  std::optional<Eigen::Vector2d> last_xy_;
  std::optional<controllers::InputVector> last_u_;
  std::optional<double> inside_since_;      // settle candidate
  std::vector<bool> hit_;
  long broken_in_ = -1;                          // last control step counted inadmissible
  std::array<long, kLimitCount> limit_broken_in_{-1, -1, -1, -1};  // the same, per limit
  // Sums of squared errors for SensingMetrics' RMS values.
  double position_error_sq_ = 0.0;
  double velocity_error_sq_ = 0.0;
  controllers::StateVector state_error_sq_ = controllers::StateVector::Zero();
};

}  // namespace testbed::engine
