// An obstacle of a scene as plain configuration: its shape, its prescribed motion and, for
// a free body on the dynamic plant, its mass. A new motion is one struct here, one
// evaluation in obstacle_motion.cpp and one schema entry in scene_schema.cpp.
// Units, bounds and meanings of the fields: the schema (scene/scene_schema.cpp), printed by
// `testbed schema` and in docs/scene-format.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "config/enum_names.h"
#include "controllers/observation.h"

namespace testbed::scene {

enum class ShapeType { kCylinder, kBox, kSphere };
inline constexpr config::EnumNames<ShapeType, 3> kShapeTypeNames{
    "shape type",
    {{{ShapeType::kCylinder, "cylinder"}, {ShapeType::kBox, "box"}, {ShapeType::kSphere, "sphere"}}}};
constexpr const auto& NamesOf(config::Tag<ShapeType>) { return kShapeTypeNames; }
inline std::string_view ToString(ShapeType t) { return kShapeTypeNames.Name(t); }

// Every shape stands on the ground (z = 0), upright.
struct ShapeConfig {
  ShapeType type = ShapeType::kCylinder;
  double radius = 0.25;
  double height = 1.0;
  Eigen::Vector3d size = {0.5, 0.5, 1.0};
  double yaw = 0.0;
  std::string mesh;
};

// Height of the obstacle's top above the ground (m).
double TopHeight(const ShapeConfig& shape);

// The obstacle's outline in the plane, as controllers see it.
controllers::ObstacleFootprint FootprintOf(const ShapeConfig& shape);

// Radius of the bounding circle of the obstacle's footprint about its centre (m):
// controllers::FootprintDiscRadius of FootprintOf.
double FootprintRadius(const ShapeConfig& shape);

// Prescribed motions of an obstacle's centre in the plane (spec "Obstacle motions").
struct FixedMotion {
  static constexpr std::string_view kName = "fixed";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
};

struct ConstantVelocityMotion {
  static constexpr std::string_view kName = "constant_velocity";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

struct ConstantAccelerationMotion {
  static constexpr std::string_view kName = "constant_acceleration";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();
};

struct CircularMotion {
  static constexpr std::string_view kName = "circular";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double angular_rate = 0.0;
  double angular_acceleration = 0.0;
};

struct WaypointsMotion {
  static constexpr std::string_view kName = "waypoints";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> waypoints;
  double speed = 0.0;
  bool loop = false;
};

// Waypoints with arrival times, linear in between: the form recorded trajectories come in.
struct TimedWaypointsMotion {
  static constexpr std::string_view kName = "waypoints_timed";
  std::vector<Eigen::Vector3d> waypoints;
};

using MotionConfig = std::variant<FixedMotion, ConstantVelocityMotion, ConstantAccelerationMotion,
                                  CircularMotion, WaypointsMotion, TimedWaypointsMotion>;

std::string_view MotionName(const MotionConfig& motion);  // "fixed", ...

struct ObstacleConfig {
  std::string name;  // the loader gives DefaultObstacleName to an unnamed one
  ShapeConfig shape;
  MotionConfig motion;
  double mass = 0.0;
};

// The name of an obstacle the scene does not name: obstacle<N>, N its 1-based position.
std::string DefaultObstacleName(size_t index);

}  // namespace testbed::scene
