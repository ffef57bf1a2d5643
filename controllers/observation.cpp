#include "controllers/observation.h"

#include <cmath>

namespace testbed::controllers {

double FootprintDiscRadius(const ObstacleFootprint& f) {
  return f.kind == ObstacleFootprint::Kind::kDisc ? f.radius : std::hypot(f.half_extents.x(), f.half_extents.y());
}

std::optional<Eigen::Vector2d> NearestObstacleCentre(const Eigen::Vector2d& xy,
                                                     const std::vector<ObstacleObservation>& obstacles) {
  std::optional<Eigen::Vector2d> best;
  double best_d2 = 0.0;
  for (const ObstacleObservation& ob : obstacles) {
    const double d2 = (ob.centre - xy).squaredNorm();
    if (!best || d2 < best_d2) {
      best = ob.centre;
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace testbed::controllers
