// A scene: everything one run needs (timing, plant, robot, start, goal, obstacles and
// their motions, controller, outputs, expectations). Plain configuration with the spec's
// defaults; scene_schema.h declares its YAML form, scene_validation.h its rules.
// Units, bounds and meanings of the fields: the schema (scene/scene_schema.cpp), printed by
// `testbed schema` and in docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "config/node.h"
#include "config/enum_names.h"
#include "config/render_output_config.h"
#include "controllers/bicycle_model.h"
#include "controllers/controller_config.h"
#include "scene/obstacle_config.h"
#include "scene/plot_output_config.h"
#include "scene/robot_config.h"
#include "scene/sensing_config.h"

namespace testbed::scene {

enum class PlantType { kKinematic, kDynamic };
inline constexpr config::EnumNames<PlantType, 2> kPlantTypeNames{
    "plant", {{{PlantType::kKinematic, "kinematic"}, {PlantType::kDynamic, "dynamic"}}}};
constexpr const auto& NamesOf(config::Tag<PlantType>) { return kPlantTypeNames; }
inline std::string_view ToString(PlantType p) { return kPlantTypeNames.Name(p); }

struct GoalConfig {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double tolerance = 0.1;
};

struct OutputConfig {
  bool trajectory = true;
  PlotOutputConfig plots;
  config::RenderOutputConfig render;
};

// Optional assertions checked by `check` (absent = not asserted).
struct ExpectConfig {
  std::optional<bool> collision;
  std::optional<double> reach_within;
  std::optional<double> min_clearance_above;
  std::optional<double> final_error_below;
  std::optional<long> max_riccati_failures;
  std::optional<bool> admissible;
  std::optional<bool> filter_slack;
  bool empty() const {
    return !collision && !reach_within && !min_clearance_above && !final_error_below &&
           !max_riccati_failures && !admissible && !filter_slack;
  }
};

struct Scene {
  std::string name = "unnamed";
  std::string description;
  std::string source_path;          // file the scene came from ("" if built in code)
  // Where each key naming a file (a mesh, a plug-in's library) and a plug-in's params were
  // written, so that a problem found when the file is read or the plug-in loaded names its
  // place. Filled by the loader.
  std::map<std::string, config::Source> key_sources;
  double duration = 10.0;
  double dt = 0.001;
  double control_period = 0.01;
  bool stop_on_collision = false;
  PlantType plant = PlantType::kKinematic;
  long seed = 0;
  RobotConfig robot;
  DynamicsConfig dynamics;
  controllers::StateVector start = controllers::StateVector::Zero();
  GoalConfig goal;
  std::vector<ObstacleConfig> obstacles;
  controllers::ControllerConfig controller;
  SensingConfig sensing;
  OutputConfig output;
  ExpectConfig expect;
};

}  // namespace testbed::scene
