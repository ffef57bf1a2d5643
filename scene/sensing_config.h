// A scene's imperfect sensing and actuation as plain configuration (the `sensing:` block):
// what the controller is shown of the obstacles and of the robot's state (noise, bias,
// range, field of view, dropout, latency, sensing period) and what reaches the plant
// (input delay, a disturbance acceleration). Everything is off by default; docs/sensing.md.
// Units, bounds and meanings of the fields: the schema (scene/sensing_config.cpp), printed
// by `testbed schema` and in docs/scene-format.md.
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
  double position_std = 0.0;
  double velocity_std = 0.0;
  Eigen::Vector2d position_bias = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_bias = Eigen::Vector2d::Zero();
  std::optional<double> range;
  double field_of_view = 6.283185307179586;
  double dropout = 0.0;
  DropoutPolicy on_dropout = DropoutPolicy::kHold;
  double latency = 0.0;
  std::optional<double> period;
  bool operator==(const ObstacleSensingConfig&) const = default;
};

struct StateSensingConfig {
  controllers::StateVector noise_std = controllers::StateVector::Zero();
  double latency = 0.0;
  bool operator==(const StateSensingConfig&) const = default;
};

// A disturbance on the robot's motion, every physics step: mean plus Gaussian noise.
struct DisturbanceConfig {
  double accel = 0.0;
  double accel_std = 0.0;
  double yaw_rate = 0.0;
  double yaw_rate_std = 0.0;
  bool operator==(const DisturbanceConfig&) const = default;
};

struct ActuationConfig {
  double input_delay = 0.0;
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
