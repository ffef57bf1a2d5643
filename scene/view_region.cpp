#include "scene/view_region.h"

#include <algorithm>
#include <cmath>

#include "scene/obstacle_config.h"
#include "scene/robot_config.h"

namespace testbed::scene {

namespace {

constexpr double kFar = 1e4;      // m: beyond it a point is a diverged run's
constexpr double kMargin = 0.1;   // of the larger side, all round

bool Usable(const Eigen::Vector2d& p) { return p.allFinite() && p.cwiseAbs().maxCoeff() < kFar; }

}  // namespace

ViewRegion::ViewRegion(const Scene& scene, std::optional<double> reach_time)
    : reach_time_(reach_time), lo_(scene.start.head<2>()), hi_(scene.start.head<2>()) {
  const controllers::RobotGeometry g = GeometryOf(scene.robot);
  // The body's farthest corner from the rear axle.
  body_reach_ = std::hypot(std::max(g.body_length - g.body_rear_overhang, g.body_rear_overhang), g.body_width / 2);
  for (const ObstacleConfig& o : scene.obstacles) obstacle_reach_.push_back(FootprintRadius(o.shape));
  Include(scene.start.head<2>(), body_reach_);
  Include(scene.goal.position, scene.goal.tolerance);
}

void ViewRegion::Include(const Eigen::Vector2d& p, double radius) {
  if (!Usable(p)) return;
  lo_ = lo_.cwiseMin((p.array() - radius).matrix());
  hi_ = hi_.cwiseMax((p.array() + radius).matrix());
}

void ViewRegion::Add(double t, const Eigen::Vector2d& robot, const std::vector<Eigen::Vector2d>& obstacles) {
  Include(robot, body_reach_);
  if (reach_time_ && t > *reach_time_) return;
  for (size_t i = 0; i < obstacles.size() && i < obstacle_reach_.size(); ++i) Include(obstacles[i], obstacle_reach_[i]);
}

Eigen::Vector4d ViewRegion::Region() const {
  const double margin = kMargin * (hi_ - lo_).maxCoeff();
  return {lo_.x() - margin, hi_.x() + margin, lo_.y() - margin, hi_.y() + margin};
}

}  // namespace testbed::scene
