// The controller block of a scene as plain configuration: the nominal law (SDRE with one
// of the cost shapings and the paper's LQR baseline, each with its weights Q and R and the
// Riccati solver's acceptance thresholds; pure pursuit; or a plug-in) and the safety
// filter. A new cost is one struct here, one evaluation in cost_shaping.cpp and one schema
// entry in controller_config.cpp; a new law, docs/architecture.md "Where a new thing goes".
// Units, bounds and meanings of the fields: the schema (controllers/controller_config.cpp),
// printed by `testbed schema` and in docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "config/config_issue.h"
#include "config/node.h"
#include "config/schema_fwd.h"
#include "controllers/safety_filter_config.h"
#include "math/care_options.h"

namespace testbed::controllers {

// Cost shapings of the SDRE state weight (spec "Cost shaping"; formulas in
// docs/scene-format.md). Their constants sit under `controller.apf`.
struct PpfCost {  // this paper, eq. 24–26
  static constexpr std::string_view kName = "ppf";
  double w = 1.0;
  double s = 1.0;
  double r_ob = 0.5;
};

struct Mohammadi2016Cost {  // paper ref. [30], eq. 27–28
  static constexpr std::string_view kName = "mohammadi2016";
  double w = 1000.0;
  double r_ob = 0.5;
};

struct Rostami2018Cost {  // paper ref. [31]
  static constexpr std::string_view kName = "rostami2018";
  double m = 5.0;
  double z = 2.0;
  double offset = 0.1;
};

struct NoCost {  // plain SDRE regulation with the base weights
  static constexpr std::string_view kName = "none";
};

using CostConfig = std::variant<PpfCost, Mohammadi2016Cost, Rostami2018Cost, NoCost>;

// Linearisation point of the LQR baseline (paper §4).
struct WorkingPoint {
  double theta = 0.7;
  double v = 1.42;
  double phi = 0.33;
};

// What the laws that solve a Riccati equation (SDRE, LQR) are weighted by: the base state
// weights Q, the input weights R and the solver's acceptance thresholds (`controller.Q`,
// `.R`, `.riccati`).
struct RiccatiWeights {
  Eigen::Matrix<double, 5, 1> q_base = {50, 50, 1, 1, 30};
  Eigen::Vector2d r_diag = {5.0, 5.0};
  math::CareOptions riccati;
};

struct SdreConfig {
  static constexpr std::string_view kName = "sdre";
  CostConfig cost;
  Eigen::Vector3d alpha = {0.3, 0.7, 0.5};
  double epsilon = 1e-3;
  double v_floor = 0.01;
  RiccatiWeights weights;
};

struct LqrConfig {
  static constexpr std::string_view kName = "lqr";
  WorkingPoint working_point;
  RiccatiWeights weights;
};

// Pure pursuit of the goal with time-to-collision braking (controllers/pure_pursuit_controller.h).
struct PurePursuitConfig {
  static constexpr std::string_view kName = "pure_pursuit";
  double lookahead = 1.0;
  double cruise_speed = 1.0;
  double slow_radius = 1.0;
  double speed_gain = 2.0;
  double steer_gain = 5.0;
  double ttc_brake = 1.5;
  double margin = 0.1;
};

// A law from a shared library (plugin/controller_plugin.h, docs/controllers.md).
struct PluginConfig {
  static constexpr std::string_view kName = "plugin";
  std::string library;         // absolute once loaded
  std::string library_sha256;  // the library's SHA-256 (hex); "" in code: not pinned
  config::Node params = config::Node::Map({});  // handed to the plug-in as JSON
};

// A Python callable, given by the Python module when it runs the scene (docs/python.md);
// the command line cannot run it.
struct PythonConfig {
  static constexpr std::string_view kName = "python";
  std::string name;  // the callable's module and qualified name, as outputs name the law
};

using LawConfig = std::variant<SdreConfig, LqrConfig, PurePursuitConfig, PluginConfig, PythonConfig>;

struct ControllerConfig {
  LawConfig law;  // `type`
  SafetyFilterConfig safety_filter;
};

std::string_view LawName(const LawConfig& law);    // "sdre", "lqr", ...
std::string_view CostName(const CostConfig& cost);  // "ppf", ...
// The SDRE's cost, or nothing for another law.
std::optional<std::string_view> CostNameOf(const ControllerConfig& config);
// The Riccati laws' weights, or nothing for another law.
const RiccatiWeights* WeightsOf(const LawConfig& law);
RiccatiWeights* WeightsOf(LawConfig* law);

const config::MapSchema<ControllerConfig>& SchemaOf(config::Tag<ControllerConfig>);
const config::MapSchema<SdreConfig>& SchemaOf(config::Tag<SdreConfig>);
const config::MapSchema<LqrConfig>& SchemaOf(config::Tag<LqrConfig>);
const config::MapSchema<PurePursuitConfig>& SchemaOf(config::Tag<PurePursuitConfig>);
const config::MapSchema<PluginConfig>& SchemaOf(config::Tag<PluginConfig>);
const config::MapSchema<PythonConfig>& SchemaOf(config::Tag<PythonConfig>);
const config::MapSchema<WorkingPoint>& SchemaOf(config::Tag<WorkingPoint>);
const config::MapSchema<PpfCost>& SchemaOf(config::Tag<PpfCost>);
const config::MapSchema<Mohammadi2016Cost>& SchemaOf(config::Tag<Mohammadi2016Cost>);
const config::MapSchema<Rostami2018Cost>& SchemaOf(config::Tag<Rostami2018Cost>);
const config::MapSchema<NoCost>& SchemaOf(config::Tag<NoCost>);

// Every rule of the controller block, for a robot of this wheelbase (m): the declared
// bounds, α (the SDC pair must stay controllable) and, for LQR, a stabilising Riccati
// solution at the working point (the safety filter's rule on the control period is
// ValidateSafetyFilter's). A plug-in's library and params are checked when it is loaded
// (MakeController), not here: checking runs its code. Keys relative to `controller`.
config::MaybeIssue ValidateController(const ControllerConfig& config, double wheelbase);

}  // namespace testbed::controllers
