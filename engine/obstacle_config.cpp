#include "engine/obstacle_config.h"

#include <cmath>

namespace testbed::engine {

double TopHeight(const ShapeConfig& shape) {
  switch (shape.type) {
    case ShapeType::kCylinder: return shape.height;
    case ShapeType::kBox: return shape.size.z();
    case ShapeType::kSphere: return 2 * shape.radius;
  }
  return 0.0;
}

double FootprintRadius(const ShapeConfig& shape) {
  if (shape.type == ShapeType::kBox) return 0.5 * std::hypot(shape.size.x(), shape.size.y());
  return shape.radius;
}

std::string_view MotionName(const MotionConfig& motion) {
  return std::visit([](const auto& m) { return m.kName; }, motion);
}

std::string DefaultObstacleName(size_t index) { return "obstacle" + std::to_string(index + 1); }

}  // namespace testbed::engine
