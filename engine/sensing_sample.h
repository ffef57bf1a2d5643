// What the sensing model showed the controller at one control step (the scene's `sensing`
// block): the state estimate and, per obstacle, the measurement used and how old it is.
// Plain data for trajectory.csv, the metrics and observers.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "controllers/bicycle_model.h"

namespace testbed::engine {

// What happened to one obstacle's measurement at a sensing step.
enum class MeasurementStatus { kMeasured, kDropped, kOutOfRange, kOutOfView };

// What the controller was shown of one obstacle at a control step.
struct ShownObstacle {
  bool present = false;  // in the observation (an obstacle never measured, or out of range or view, is not)
  bool fresh = false;    // the shown measurement holds this obstacle (not held or extrapolated)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();    // m
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  // m/s
  double age = 0.0;      // since the measurement used was taken (s)
};

// One control step of the sensing model, for trajectory.csv and the metrics.
struct SensingSample {
  controllers::StateVector state = controllers::StateVector::Zero();  // the state shown
  std::vector<ShownObstacle> obstacles;
  // Of the measurement taken at this step (a sensing step), per obstacle; empty otherwise.
  std::vector<MeasurementStatus> taken;
};

}  // namespace testbed::engine
