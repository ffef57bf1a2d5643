// The area a run's route figure and top-down video show by default: the robot's path
// (each point grown by the body's reach from the rear axle), its start, the goal with its
// tolerance, and every obstacle's footprint at its positions until the robot first reached
// the goal (at all of them when it never did), grown by 10% of the larger side all round,
// so an obstacle that walks on after the robot arrived no longer shrinks the map.
// output.plots.region and output.render.region replace it.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "scene/scene.h"

namespace testbed::scene {

class ViewRegion {
 public:
  // reach_time: when the robot first reached the goal (s; RunMetrics::reach_time).
  ViewRegion(const Scene& scene, std::optional<double> reach_time);

  // The poses at time t (s): the robot's rear-axle point and the obstacles' centres (m).
  // A point that is not finite or lies outside the scene's coordinate range (a diverged
  // run) is left out.
  void Add(double t, const Eigen::Vector2d& robot, const std::vector<Eigen::Vector2d>& obstacles);

  // [x_min, x_max, y_min, y_max] (m), the key's order; each side at most
  // config::kMaxViewSide (about its centre), so the renderer can frame it.
  Eigen::Vector4d Region() const;

 private:
  void Include(const Eigen::Vector2d& p, double radius);

  std::optional<double> reach_time_;
  double body_reach_ = 0.0;               // m
  std::vector<double> obstacle_reach_;    // per obstacle: its footprint's radius (m)
  Eigen::Vector2d lo_, hi_;               // m
};

}  // namespace testbed::scene
