#include "engine/bullet_shapes.h"

#include <algorithm>
#include <stdexcept>

namespace testbed::engine {

btDefaultCollisionConstructionInfo PoolsFor(std::size_t pairs) {
  constexpr std::size_t kMaxPooledPairs = 513;
  btDefaultCollisionConstructionInfo info;
  const int pooled = static_cast<int>(std::min(pairs, kMaxPooledPairs));
  info.m_defaultMaxPersistentManifoldPoolSize = pooled;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 2 * pooled;
  return info;
}

btScalar MarginFor(const btVector3& half_extents) {
  const double smallest = std::min({half_extents.x(), half_extents.y(), half_extents.z()});
  return static_cast<btScalar>(std::min(kShapeMargin, 0.1 * smallest));
}

std::unique_ptr<btConvexShape> MakeObstacleShape(const scene::ShapeConfig& shape) {
  switch (shape.type) {
    case scene::ShapeType::kCylinder: {
      const btVector3 half = BtVector(shape.radius, shape.radius, shape.height / 2);
      auto cylinder = std::make_unique<btCylinderShapeZ>(half);
      cylinder->setMargin(MarginFor(half));
      return cylinder;
    }
    case scene::ShapeType::kBox: {
      const btVector3 half = BtVector(shape.size.x() / 2, shape.size.y() / 2, shape.size.z() / 2);
      auto box = std::make_unique<btBoxShape>(half);
      box->setMargin(MarginFor(half));
      return box;
    }
    case scene::ShapeType::kSphere:
      // A point core with margin = radius: exact, nothing to tune.
      return std::make_unique<btSphereShape>(static_cast<btScalar>(shape.radius));
  }
  throw std::invalid_argument("MakeObstacleShape: unknown obstacle shape type");
}

}  // namespace testbed::engine
