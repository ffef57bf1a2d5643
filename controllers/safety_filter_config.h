// The safety filter of a scene's controller block as plain configuration: none, or the
// control-barrier-function filter of docs/cbf.md (a QP that changes the nominal input as
// little as possible so that one barrier condition per nearby obstacle, the speed and
// steering limits and the input bounds hold).
// Units, bounds and meanings of the fields: the schema
// (controllers/safety_filter_config.cpp), printed by `testbed schema` and in
// docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <variant>

#include "config/config_issue.h"
#include "config/schema_fwd.h"

namespace testbed::controllers {

struct NoFilter {
  static constexpr std::string_view kName = "none";
};

struct CbfFilterConfig {
  static constexpr std::string_view kName = "cbf";
  double range = 3.0;
  Eigen::Vector2d gains = {2.0, 2.0};
  double obstacle_accel_bound = 1.0;
  double margin = 0.05;
  double limit_gain = 10.0;
  Eigen::Vector2d weights = {1.0, 1.0};
  double slack_weight = 1e6;
};

using SafetyFilterConfig = std::variant<NoFilter, CbfFilterConfig>;

std::string_view FilterName(const SafetyFilterConfig& filter);  // "none", "cbf"
inline bool HasFilter(const SafetyFilterConfig& filter) { return !std::holds_alternative<NoFilter>(filter); }

const config::MapSchema<SafetyFilterConfig>& SchemaOf(config::Tag<SafetyFilterConfig>);
const config::MapSchema<NoFilter>& SchemaOf(config::Tag<NoFilter>);
const config::MapSchema<CbfFilterConfig>& SchemaOf(config::Tag<CbfFilterConfig>);

// Every rule of the filter block for a controller stepped every control_period (s): the
// declared bounds, and limit_gain · control_period ≤ 1 (so that the sampled speed and
// steering rows keep |v| and |φ| within their limits, docs/cbf.md). Keys relative to
// `safety_filter`.
config::MaybeIssue ValidateSafetyFilter(const SafetyFilterConfig& filter, double control_period);

}  // namespace testbed::controllers
