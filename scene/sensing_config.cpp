#include "scene/sensing_config.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "config/schema.h"
#include "scene/scene_limits.h"

namespace testbed::scene {
namespace {

using config::kNonNegative;
using config::kPositive;
using config::MapSchema;
using config::Tag;

constexpr config::Range kProbability{0.0, false, 1.0, false};
constexpr config::Range kFieldOfView{0.0, true, 2.0 * std::numbers::pi, false, "2*pi"};

// A time of the block that is not a whole number of control periods, as an issue at `key`.
// (Each time is 0 or control_period by default, so the key at fault is always one written.)
// The scene's own rule (scene_limits.h), so that 1e-12 s is not taken for 0 periods.
config::MaybeIssue CheckPeriods(double time, double control_period, const std::string& key) {
  const double ratio = time / control_period;
  if (IsWholeRatio(ratio)) return std::nullopt;
  const std::string leaf = key.substr(key.rfind('.') + 1);
  return config::Issue(key, leaf + " = " + config::MessageNumber(time) + " s is not a whole multiple of control_period = " +
                           config::MessageNumber(control_period) + " s (ratio " + config::MessageNumber(ratio) + ")");
}

}  // namespace

const MapSchema<ObstacleSensingConfig>& SchemaOf(Tag<ObstacleSensingConfig>) {
  using O = ObstacleSensingConfig;
  static const MapSchema<O> schema = MapSchema<O>()
      .Field("position_std", &O::position_std,
             {.unit = "m", .range = kNonNegative, .doc = "σ of the Gaussian noise on each coordinate of a centre"})
      .Field("velocity_std", &O::velocity_std,
             {.unit = "m/s", .range = kNonNegative, .doc = "σ of the Gaussian noise on each velocity component"})
      .Field("position_bias", &O::position_bias, {.unit = "m", .doc = "added to every measured centre", .shape = "[bx, by]"})
      .Field("velocity_bias", &O::velocity_bias,
             {.unit = "m/s", .doc = "added to every measured velocity", .shape = "[bvx, bvy]"})
      .Field("range", &O::range,
             {.unit = "m", .range = kPositive,
              .doc = "an obstacle whose centre is farther from the rear-axle midpoint is not seen",
              .default_doc = "unlimited"})
      .Field("field_of_view", &O::field_of_view,
             {.unit = "rad", .range = kFieldOfView,
              .doc = "full angle, centred on the robot's true heading, in which centres are seen",
              .default_doc = "2π (all round)"})
      .Field("dropout", &O::dropout,
             {.range = kProbability, .doc = "probability that one obstacle's measurement is lost"})
      .Field("on_dropout", &O::on_dropout,
             {.doc = "a lost measurement: `hold` the last one, or `extrapolate` it at its velocity"})
      .Field("latency", &O::latency,
             {.unit = "s", .range = kNonNegative,
              .doc = "the controller sees the measurement taken this long ago (the t = 0 one before it); a "
                     "whole multiple of control_period"})
      .Field("period", &O::period,
             {.unit = "s", .range = kPositive,
              .doc = "between measurements; a whole multiple of control_period", .default_doc = "control_period"});
  return schema;
}

const MapSchema<StateSensingConfig>& SchemaOf(Tag<StateSensingConfig>) {
  using S = StateSensingConfig;
  static const MapSchema<S> schema = MapSchema<S>()
      .Field("noise_std", &S::noise_std,
             {.unit = "m, m, rad, m/s, rad", .range = kNonNegative,
              .doc = "σ of the Gaussian noise on each state component", .shape = "[x, y, theta, v, phi]"})
      .Field("latency", &S::latency,
             {.unit = "s", .range = kNonNegative,
              .doc = "the controller sees the state measured this long ago (the t = 0 one before it); a whole "
                     "multiple of control_period"});
  return schema;
}

const MapSchema<DisturbanceConfig>& SchemaOf(Tag<DisturbanceConfig>) {
  using D = DisturbanceConfig;
  static const MapSchema<D> schema = MapSchema<D>()
      .Field("accel", &D::accel, {.unit = "m/s^2", .doc = "constant longitudinal acceleration added to v̇"})
      .Field("accel_std", &D::accel_std,
             {.unit = "m/s^2", .range = kNonNegative, .doc = "σ of a Gaussian part drawn every physics step"})
      .Field("yaw_rate", &D::yaw_rate, {.unit = "rad/s", .doc = "constant yaw rate added to θ̇"})
      .Field("yaw_rate_std", &D::yaw_rate_std,
             {.unit = "rad/s", .range = kNonNegative, .doc = "σ of a Gaussian part drawn every physics step"});
  return schema;
}

const MapSchema<ActuationConfig>& SchemaOf(Tag<ActuationConfig>) {
  using A = ActuationConfig;
  static const MapSchema<A> schema = MapSchema<A>()
      .Field("input_delay", &A::input_delay,
             {.unit = "s", .range = kNonNegative,
              .doc = "the plant receives each command this late (zero input before the first); a whole "
                     "multiple of control_period"})
      .Field("disturbance", &A::disturbance,
             {.doc = "on the robot's motion; on the dynamic plant a force and a torque on the chassis"});
  return schema;
}

const MapSchema<SensingConfig>& SchemaOf(Tag<SensingConfig>) {
  using S = SensingConfig;
  static const MapSchema<S> schema = MapSchema<S>()
      .Field("obstacles", &S::obstacles, {.doc = "what the controller is shown of the obstacles"})
      .Field("state", &S::state, {.doc = "the robot's state estimate"})
      .Field("actuation", &S::actuation, {.doc = "what reaches the plant"});
  return schema;
}

long ControlPeriods(double time, double control_period) { return std::lround(time / control_period); }

config::MaybeIssue ValidateSensing(const SensingConfig& sensing, double control_period) {
  if (config::MaybeIssue issue = SchemaOf(Tag<SensingConfig>{}).Check(sensing)) return issue;
  const std::vector<std::pair<std::string, double>> times = {
      {"obstacles.latency", sensing.obstacles.latency},
      {"obstacles.period", sensing.obstacles.period.value_or(control_period)},
      {"state.latency", sensing.state.latency},
      {"actuation.input_delay", sensing.actuation.input_delay}};
  for (const auto& [key, time] : times) {
    if (config::MaybeIssue issue = CheckPeriods(time, control_period, key)) return issue;
  }
  return std::nullopt;
}

}  // namespace testbed::scene
