// A scene: everything one run needs (timing, plant, robot, start, goal, obstacles and
// their motions, controller, outputs, expectations). Plain configuration with the spec's
// defaults; scene_schema.h declares its YAML form, scene_validation.h its rules.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // (x_d, y_d) (m)
  double tolerance = 0.1;                              // reach_tolerance (m)
};

struct OutputConfig {
  bool trajectory = true;  // write trajectory.csv
  PlotOutputConfig plots;  // `run` / `compare` draw plots/ with gnuplot
  config::RenderOutputConfig render;
};

// Optional assertions checked by `check` (absent = not asserted).
struct ExpectConfig {
  std::optional<bool> collision;             // collision happened / did not
  std::optional<double> reach_within;        // reach_time ≤ this (s)
  std::optional<double> min_clearance_above; // min_clearance ≥ this (m)
  std::optional<double> final_error_below;   // final_error ≤ this (m)
  std::optional<long> max_riccati_failures;  // riccati_failures ≤ this
  std::optional<bool> admissible;            // admissible equals this
  std::optional<bool> filter_slack;          // the safety filter needed its slack / never did
  bool empty() const {
    return !collision && !reach_within && !min_clearance_above && !final_error_below &&
           !max_riccati_failures && !admissible && !filter_slack;
  }
};

struct Scene {
  std::string name = "unnamed";
  std::string description;
  std::string source_path;          // file the scene came from ("" if built in code)
  // Where each key naming a file (a mesh) was written, "FILE:LINE:COLUMN" (or the option),
  // so that a problem found when the file is read names its place. Filled by the loader.
  std::map<std::string, std::string> file_key_places;
  double duration = 10.0;           // simulated time (s)
  double dt = 0.001;                // physics step (s)
  double control_period = 0.01;     // controller period, a multiple of dt (s)
  bool stop_on_collision = false;   // end the run at the first contact
  PlantType plant = PlantType::kKinematic;
  long seed = 0;                    // the source of every random draw of the run (sensing)
  RobotConfig robot;
  DynamicsConfig dynamics;          // used by plant: dynamic
  controllers::StateVector start = controllers::StateVector::Zero();  // s at t = 0
  GoalConfig goal;
  std::vector<ObstacleConfig> obstacles;
  controllers::ControllerConfig controller;
  SensingConfig sensing;            // imperfect sensing and actuation; ideal by default
  OutputConfig output;
  ExpectConfig expect;
};

}  // namespace testbed::scene
