#include "scene/view_region.h"

#include <algorithm>
#include <cmath>

#include "config/view_region_config.h"
#include "scene/obstacle_config.h"
#include "scene/robot_config.h"
#include "scene/scene_limits.h"

namespace testbed::scene {

namespace {

constexpr double kMargin = 0.1;  // of the larger side, all round

// Beyond the scene's coordinate range a point is a diverged run's.
bool Usable(const Eigen::Vector2d& p) {
  return p.allFinite() && p.cwiseAbs().maxCoeff() <= kCoordinateRange.hi;
}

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
  Eigen::Vector2d lo = lo_.array() - margin, hi = hi_.array() + margin;
  // Each side at most config::kMaxViewSide, about its centre: what the renderer can frame.
  for (int i = 0; i < 2; ++i) {
    const double half = std::min(hi[i] - lo[i], config::kMaxViewSide) / 2, centre = (lo[i] + hi[i]) / 2;
    lo[i] = centre - half;
    hi[i] = centre + half;
  }
  return {lo.x(), hi.x(), lo.y(), hi.y()};
}

}  // namespace testbed::scene
