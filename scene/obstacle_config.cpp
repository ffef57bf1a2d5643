#include "scene/obstacle_config.h"

#include <cmath>

namespace testbed::scene {

double TopHeight(const ShapeConfig& shape) {
  switch (shape.type) {
    case ShapeType::kCylinder: return shape.height;
    case ShapeType::kBox: return shape.size.z();
    case ShapeType::kSphere: return 2 * shape.radius;
  }
  return 0.0;
}

controllers::ObstacleFootprint FootprintOf(const ShapeConfig& shape) {
  controllers::ObstacleFootprint f;
  if (shape.type == ShapeType::kBox) {
    f.kind = controllers::ObstacleFootprint::Kind::kBox;
    f.half_extents = 0.5 * shape.size.head<2>();
    f.yaw = shape.yaw;
  } else {
    f.radius = shape.radius;
  }
  return f;
}

double FootprintRadius(const ShapeConfig& shape) { return controllers::FootprintDiscRadius(FootprintOf(shape)); }

std::string_view MotionName(const MotionConfig& motion) {
  return std::visit([](const auto& m) { return m.kName; }, motion);
}

std::string DefaultObstacleName(size_t index) { return "obstacle" + std::to_string(index + 1); }

}  // namespace testbed::scene
