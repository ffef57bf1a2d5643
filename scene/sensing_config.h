// A scene's imperfect sensing and actuation as plain configuration (the `sensing:` block):
// what the controller is shown of the obstacles and of the robot's state (noise, bias,
// range, field of view, dropout, latency, sensing period) and what reaches the plant
// (input delay, a disturbance acceleration). Everything is off by default; docs/sensing.md.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "config/config_issue.h"
#include "config/enum_names.h"
#include "config/schema_fwd.h"
#include "controllers/bicycle_model.h"

namespace testbed::scene {

// What the controller is given for an obstacle whose measurement was dropped.
enum class DropoutPolicy { kHold, kExtrapolate };
inline constexpr config::EnumNames<DropoutPolicy, 2> kDropoutPolicyNames{
    "dropout policy", {{{DropoutPolicy::kHold, "hold"}, {DropoutPolicy::kExtrapolate, "extrapolate"}}}};
constexpr const auto& NamesOf(config::Tag<DropoutPolicy>) { return kDropoutPolicyNames; }

struct ObstacleSensingConfig {
  double position_std = 0.0;                                 // σ per axis of the centre (m)
  double velocity_std = 0.0;                                 // σ per axis of the velocity (m/s)
  Eigen::Vector2d position_bias = Eigen::Vector2d::Zero();   // added to every centre (m)
  Eigen::Vector2d velocity_bias = Eigen::Vector2d::Zero();   // added to every velocity (m/s)
  std::optional<double> range;    // centres farther from the robot's axle are not seen (m); none: unlimited
  double field_of_view = 6.283185307179586;  // full angle about the true heading (rad), (0, 2π]
  double dropout = 0.0;                      // probability that a measurement is lost
  DropoutPolicy on_dropout = DropoutPolicy::kHold;
  double latency = 0.0;                      // a measurement reaches the controller this late (s)
  std::optional<double> period;              // between measurements (s); none: every control step
  bool operator==(const ObstacleSensingConfig&) const = default;
};

struct StateSensingConfig {
  controllers::StateVector noise_std = controllers::StateVector::Zero();  // σ of x, y (m), θ (rad), v (m/s), φ (rad)
  double latency = 0.0;                                                   // s
  bool operator==(const StateSensingConfig&) const = default;
};

// A disturbance on the robot's motion, every physics step: mean plus Gaussian noise.
struct DisturbanceConfig {
  double accel = 0.0;           // longitudinal acceleration added to v̇ (m/s²)
  double accel_std = 0.0;       // σ of its Gaussian part, drawn per physics step (m/s²)
  double yaw_rate = 0.0;        // added to θ̇ (rad/s)
  double yaw_rate_std = 0.0;    // σ, drawn per physics step (rad/s)
  bool operator==(const DisturbanceConfig&) const = default;
};

struct ActuationConfig {
  double input_delay = 0.0;     // the plant receives each command this late (s); zero input before
  DisturbanceConfig disturbance;
  bool operator==(const ActuationConfig&) const = default;
};

struct SensingConfig {
  ObstacleSensingConfig obstacles;
  StateSensingConfig state;
  ActuationConfig actuation;
  bool operator==(const SensingConfig&) const = default;
};

// Whether anything differs from the ideal (every default): only then does a run draw
// noise, keep measurement histories and write the measured columns.
inline bool HasSensing(const SensingConfig& s) { return !(s == SensingConfig{}); }

const config::MapSchema<SensingConfig>& SchemaOf(config::Tag<SensingConfig>);
const config::MapSchema<ObstacleSensingConfig>& SchemaOf(config::Tag<ObstacleSensingConfig>);
const config::MapSchema<StateSensingConfig>& SchemaOf(config::Tag<StateSensingConfig>);
const config::MapSchema<ActuationConfig>& SchemaOf(config::Tag<ActuationConfig>);
const config::MapSchema<DisturbanceConfig>& SchemaOf(config::Tag<DisturbanceConfig>);

// Every rule of the block for a controller stepped every control_period (s): the declared
// bounds, and every time (latencies, period, input delay) a whole multiple of the control
// period (relative tolerance 1e-9). Keys relative to `sensing`.
config::MaybeIssue ValidateSensing(const SensingConfig& sensing, double control_period);

// A time of the block in control periods (ValidateSensing has checked it is whole).
long ControlPeriods(double time, double control_period);

}  // namespace testbed::scene
