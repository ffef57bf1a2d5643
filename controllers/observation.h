// What a controller sees at a control step: time, the robot's measured state, geometry and
// input limits, the goal and its tolerance, the control period, and per known obstacle its measured centre, velocity and footprint,
// whether this step's measurement holds it and how old the one used is. Without a sensing
// block every obstacle is there, exactly and freshly; with one (engine/sensing_model.h),
// obstacles never measured or now out of range or view are left out.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/input_limits.h"
#include "controllers/robot_geometry.h"

namespace testbed::controllers {

// An obstacle's outline in the plane.
struct ObstacleFootprint {
  enum class Kind { kDisc, kBox };
  Kind kind = Kind::kDisc;
  double radius = 0.25;                                      // kDisc (m)
  Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();    // kBox, along its axes (m)
  double yaw = 0.0;                                          // kBox orientation (rad)
};

// The radius of the disc bounding a footprint about its centre (m): a box's half diagonal.
double FootprintDiscRadius(const ObstacleFootprint& f);

struct ObstacleObservation {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();    // m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  ObstacleFootprint footprint;
  bool seen = true;   // false: this step's measurement was lost; the last one, held or extrapolated
  double age = 0.0;   // time since the measurement was taken (s)
};

struct Observation {
  double time = 0.0;                                     // s
  StateVector state = StateVector::Zero();               // measured s
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();        // (x_d, y_d) (m)
  double goal_tolerance = 0.1;                           // reached when closer than this (m)
  std::vector<ObstacleObservation> obstacles;
  RobotGeometry robot;
  InputLimits limits;
  double control_period = 0.01;                          // the input is held this long (s)
};

// The centre of the obstacle nearest to `xy` (m), held ones included, or nothing when the
// observation has none.
std::optional<Eigen::Vector2d> NearestObstacleCentre(const Eigen::Vector2d& xy,
                                                     const std::vector<ObstacleObservation>& obstacles);

}  // namespace testbed::controllers
