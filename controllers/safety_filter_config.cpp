#include "controllers/safety_filter_config.h"

#include "config/schema.h"

namespace testbed::controllers {

using config::kPositive;
using config::MapSchema;
using config::Tag;

std::string_view FilterName(const SafetyFilterConfig& filter) {
  return std::visit([](const auto& f) { return f.kName; }, filter);
}

const MapSchema<NoFilter>& SchemaOf(Tag<NoFilter>) {
  static const MapSchema<NoFilter> schema;
  return schema;
}

const MapSchema<CbfFilterConfig>& SchemaOf(Tag<CbfFilterConfig>) {
  using C = CbfFilterConfig;
  static const MapSchema<C> schema = MapSchema<C>()
      .Field("range", &C::range,
             {.unit = "m", .range = kPositive,
              .doc = "an obstacle gets a barrier row while its barrier h (gap between the discs, margin "
                     "included) is at most this"})
      .Field("gains", &C::gains,
             {.unit = "1/s", .range = kPositive,
              .doc = "class-K gains of the second-order barrier: ḧ + (k1 + k2)·ḣ + k1·k2·h ≥ 0",
              .shape = "[k1, k2]"})
      .Field("obstacle_accel_bound", &C::obstacle_accel_bound,
             {.unit = "m/s²", .range = config::kNonNegative,
              .doc = "the obstacles' acceleration the barrier rows allow for (worst direction)"})
      .Field("margin", &C::margin,
             {.unit = "m", .range = config::kNonNegative, .doc = "added to the robot's and the obstacle's disc radii"})
      .Field("limit_gain", &C::limit_gain,
             {.unit = "1/s", .range = kPositive,
              .doc = "class-K gain of the speed and steering-angle rows; at most 1/control_period"})
      .Field("weights", &C::weights,
             {.unit = "s⁴/m², s²/rad²", .range = kPositive,
              .doc = "W of ‖u − u_nom‖²_W, the change of the nominal input", .shape = "[Wa, Womega]"})
      .Field("slack_weight", &C::slack_weight,
             {.unit = "s⁴/m²", .range = kPositive,
              .doc = "ρ of ρ‖δ‖², the cost of the slack on the obstacle rows"});
  return schema;
}

const MapSchema<SafetyFilterConfig>& SchemaOf(Tag<SafetyFilterConfig>) {
  // Built in place: copying a chained temporary makes GCC 12 warn (falsely) that the
  // variant's inactive alternative is read uninitialised.
  static const MapSchema<SafetyFilterConfig> schema = [] {
    MapSchema<SafetyFilterConfig> s;
    s.Variant<SafetyFilterConfig>("type", [](SafetyFilterConfig& f) -> SafetyFilterConfig& { return f; },
                                  {.what = "safety filter",
                                   .doc = "`none`, or `cbf`: the barrier-function QP of docs/cbf.md"});
    return s;
  }();
  return schema;
}

config::MaybeIssue ValidateSafetyFilter(const SafetyFilterConfig& filter, double control_period) {
  if (config::MaybeIssue issue = SchemaOf(Tag<SafetyFilterConfig>{}).Check(filter)) return issue;
  const auto* cbf = std::get_if<CbfFilterConfig>(&filter);
  if (cbf && cbf->limit_gain * control_period > 1.0 + 1e-12) {
    return config::Issue(std::vector<std::string>{"limit_gain"},
                         "limit_gain · control_period = " + config::MessageNumber(cbf->limit_gain * control_period) +
                             " exceeds 1: a held input could then carry |v| or |phi| past its limit within one "
                             "control period; choose limit_gain <= " +
                             config::MessageNumber(1.0 / control_period) + " 1/s");
  }
  return std::nullopt;
}

}  // namespace testbed::controllers
