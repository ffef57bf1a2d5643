// Bullet collision shapes of the scene's obstacles, shared by the collision world and
// the dynamic plant so both plants collide with the same geometry: upright shapes
// standing on the ground (z = 0), edges rounded by a sub-millimetre margin.
#pragma once

#include <btBulletCollisionCommon.h>

#include <memory>

#include "scene/scene.h"

namespace testbed::engine {

// Collision margin of Bullet's boxes and cylinders (m). btBoxShape/btCylinderShape keep
// their extents and shrink the core by the margin, so faces are exact and only edges and
// corners are rounded with this radius. Bullet's default 0.04 m would round a 0.7 m body's
// corners by 4 cm and miss corner contacts by up to 1.7 cm.
inline constexpr double kShapeMargin = 1e-4;

// A Bullet vector (single precision here) from double components (m).
inline btVector3 BtVector(double x, double y, double z) {
  return btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z));
}

// kShapeMargin, or 10% of the smallest half extent (m) for tiny shapes, so that the core
// stays non-degenerate.
btScalar MarginFor(const btVector3& half_extents);

// Pools of `pairs` contact manifolds (and twice as many collision algorithms) for a world
// that can have that many touching pairs, at most 513: Bullet's defaults (4096) take
// ~30 ms to fault in, more than a second of simulation, and pools sized for 10,000
// obstacles would be tens of MB. Pairs beyond a full pool come from the heap.
btDefaultCollisionConstructionInfo PoolsFor(std::size_t pairs);

// The obstacle's shape, centred on its own origin (cylinders along z). Throws
// std::invalid_argument for an unknown shape type.
std::unique_ptr<btConvexShape> MakeObstacleShape(const scene::ShapeConfig& shape);

}  // namespace testbed::engine
