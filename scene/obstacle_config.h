// An obstacle of a scene as plain configuration: its shape, its prescribed motion and, for
// a free body on the dynamic plant, its mass. A new motion is one struct here, one
// evaluation in obstacle_motion.cpp and one schema entry in scene_schema.cpp.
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
  double radius = 0.25;   // cylinder / sphere radius (m)
  double height = 1.0;    // cylinder height (m)
  Eigen::Vector3d size = {0.5, 0.5, 1.0};  // box full extents x, y, z (m)
  double yaw = 0.0;       // box orientation about z (rad)
  std::string mesh;       // rendering only: mesh file in metres about the centre ("" = the project's)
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
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // m
};

struct ConstantVelocityMotion {
  static constexpr std::string_view kName = "constant_velocity";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();     // m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
};

struct ConstantAccelerationMotion {
  static constexpr std::string_view kName = "constant_acceleration";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();         // m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();      // initial velocity (m/s)
  Eigen::Vector2d acceleration = Eigen::Vector2d::Zero();  // m/s²
};

struct CircularMotion {
  static constexpr std::string_view kName = "circular";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();   // on the circle (m)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m; radius = |start − centre|
  double angular_rate = 0.0;          // ω0 at t = 0, counter-clockwise (rad/s)
  double angular_acceleration = 0.0;  // dω/dt (rad/s²)
};

struct WaypointsMotion {
  static constexpr std::string_view kName = "waypoints";
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // m
  std::vector<Eigen::Vector2d> waypoints;           // the path after `start` (m)
  double speed = 0.0;                               // constant path speed (m/s)
  bool loop = false;                                // return to start and repeat
};

// Waypoints with arrival times, linear in between: the form recorded trajectories come in.
struct TimedWaypointsMotion {
  static constexpr std::string_view kName = "waypoints_timed";
  std::vector<Eigen::Vector3d> waypoints;  // (t (s), x (m), y (m)), t strictly increasing
};

using MotionConfig = std::variant<FixedMotion, ConstantVelocityMotion, ConstantAccelerationMotion,
                                  CircularMotion, WaypointsMotion, TimedWaypointsMotion>;

std::string_view MotionName(const MotionConfig& motion);  // "fixed", ...

struct ObstacleConfig {
  std::string name;  // unique within the scene (the loader gives DefaultObstacleName)
  ShapeConfig shape;
  MotionConfig motion;
  // 0: immovable, follows its motion on both plants. > 0 (kg): on the dynamic plant a free
  // rigid body (upright: it slides, never turns) that starts on its motion at t = 0, with
  // that motion's velocity, and is then moved only by contacts, friction and gravity; the
  // kinematic plant cannot push anything, so there it follows its motion as before.
  double mass = 0.0;
};

// The name of an obstacle the scene does not name: obstacle<N>, N its 1-based position.
std::string DefaultObstacleName(size_t index);

}  // namespace testbed::scene
