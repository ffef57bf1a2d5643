// Bullet collision world (contacts) plus closed-form clearances. See collision_world.h.
#include "engine/collision_world.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "engine/bullet_shapes.h"
#include "engine/obstacle_motion.h"
#include "scene/scene_validation.h"

namespace testbed::engine {
namespace {

// MinClearance skips an obstacle only when its lower bound exceeds the running minimum
// by this much (m): more than the rounding of the two double-precision formulas, so a
// skipped obstacle can never hold the minimum.
constexpr double kSkipSlack = 1e-9;

// Broadphase groups: the robot meets obstacles, obstacles never meet each other.
constexpr int kRobotGroup = 1;
constexpr int kObstacleGroup = 2;

// --- Closed-form geometry (double precision) -------------------------------------------

// Signed distance from p to the centred rectangle |x| ≤ half.x, |y| ≤ half.y (m):
// positive outside, minus the depth to the nearest edge inside.
double SignedDistanceToRect(const Eigen::Vector2d& p, const Eigen::Vector2d& half) {
  const Eigen::Vector2d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// Same for the centred box |x| ≤ half (3-D).
double SignedDistanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// A rectangle in the plane: centre (m), unit axes, half extents (m).
struct Rect {
  Eigen::Vector2d centre;
  Eigen::Vector2d u;  // first axis
  Eigen::Vector2d v;  // second axis (u rotated by +90°)
  Eigen::Vector2d half;

  Eigen::Vector2d ToLocal(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - centre;
    return {u.dot(d), v.dot(d)};
  }
  std::array<Eigen::Vector2d, 4> Corners() const {
    const Eigen::Vector2d a = half.x() * u, b = half.y() * v;
    return {centre + a + b, centre + a - b, centre - a + b, centre - a - b};
  }
  double Radius(const Eigen::Vector2d& axis) const {  // half-width of the projection
    return half.x() * std::abs(axis.dot(u)) + half.y() * std::abs(axis.dot(v));
  }
};

// Signed distance between two rectangles (m): the gap when apart, minus the minimum
// translation distance when they overlap. For convex polygons the MTD is the least
// overlap over the edge normals (separating-axis theorem), and the gap is attained at a
// corner of one of them.
double RectRectSignedDistance(const Rect& a, const Rect& b) {
  const Eigen::Vector2d d = b.centre - a.centre;
  double least_overlap = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& axis : {a.u, a.v, b.u, b.v}) {
    least_overlap =
        std::min(least_overlap, a.Radius(axis) + b.Radius(axis) - std::abs(axis.dot(d)));
  }
  if (least_overlap >= 0) return -least_overlap;
  double gap = std::numeric_limits<double>::infinity();
  for (const auto& c : b.Corners()) gap = std::min(gap, SignedDistanceToRect(a.ToLocal(c), a.half));
  for (const auto& c : a.Corners()) gap = std::min(gap, SignedDistanceToRect(b.ToLocal(c), b.half));
  return gap;
}

// Two upright prisms (footprint × height interval): their distance is the planar gap and
// the vertical gap combined by Pythagoras; when both overlap, the minimum translation is
// the cheaper of separating them in the plane or vertically.
double PrismSignedDistance(double planar, double vertical_gap, double vertical_depth) {
  if (planar > 0) return vertical_gap > 0 ? std::hypot(planar, vertical_gap) : planar;
  if (vertical_gap > 0) return vertical_gap;
  return -std::min(-planar, vertical_depth);
}


}  // namespace

struct CollisionWorld::Impl {
  struct Obstacle {
    scene::ShapeConfig shape;
    std::unique_ptr<btConvexShape> bullet_shape;
    std::unique_ptr<btCollisionObject> object;
    double top = 0.0;               // top above the ground (m)
    double footprint_radius = 0.0;  // (m)
    double yaw_cos = 1.0;           // box orientation (cos, sin of shape.yaw)
    double yaw_sin = 0.0;
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();  // centre (m)
    double lower_bound = 0.0;                      // ≤ Distance at the current poses (m)
    bool in_world = false;                         // its object is in Bullet's world
  };

  Impl(const scene::RobotConfig& robot, const std::vector<scene::ObstacleConfig>& configs);

  void PlaceRobot(const Eigen::Vector3d& pose);
  void PlaceObstacle(Obstacle& obstacle, const Eigen::Vector2d& xy);
  void SyncBulletPose(Obstacle& obstacle);
  bool SyncMembers();
  double LowerBound(const Obstacle& obstacle) const;
  Eigen::Vector2d InBodyFrame(const Eigen::Vector2d& xy) const;
  double PlanarDistance(const Obstacle& obstacle, const Eigen::Vector2d& local) const;
  double Clearance(const Obstacle& obstacle) const;
  double Distance(const Obstacle& obstacle) const;
  double BulletDistance(const Obstacle& obstacle) const;
  bool WithinContactRange(const Obstacle& obstacle) const;
  void ClearManifolds();
  std::vector<PlantContact> CollectContacts() const;

  // Destruction runs in reverse: the world goes first (detaching every object), while
  // the objects, shapes, broadphase and dispatcher it references are still alive.
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btBoxShape body_shape;
  btCollisionObject body;
  std::vector<Obstacle> obstacles;
  btCollisionWorld world{&dispatcher, &broadphase, &configuration};

  // Scratch solvers of BulletDistance (hence it is not thread-safe).
  mutable btVoronoiSimplexSolver simplex;
  mutable btGjkEpaPenetrationDepthSolver penetration;

  Eigen::Vector2d half_footprint;  // body (length/2, width/2) (m)
  double body_forward = 0.0;       // body centre ahead of the rear axle (m)
  double body_bottom = 0.0;        // (m)
  double body_top = 0.0;           // (m)
  double body_centre_z = 0.0;      // (m)
  double contact_skip = 0.0;       // Contacts() skips Bullet when all are farther (m)
  Eigen::Vector2d body_centre = Eigen::Vector2d::Zero();  // (m)
  double heading_cos = 1.0;
  double heading_sin = 0.0;
};

CollisionWorld::Impl::Impl(const scene::RobotConfig& robot, const std::vector<scene::ObstacleConfig>& configs)
    : configuration(PoolsFor(configs.size() + 8)),  // only robot–obstacle pairs exist
      body_shape(BtVector(robot.body.length / 2, robot.body.width / 2, robot.body.height / 2)) {
  const controllers::RobotGeometry g = scene::GeometryOf(robot);
  const Eigen::Vector3d centre = controllers::BodyCentreInAxleFrame(g);  // axle frame
  half_footprint = {g.body_length / 2, g.body_width / 2};
  body_forward = centre.x();
  body_bottom = g.wheel_radius;
  body_top = g.wheel_radius + g.body_height;
  body_centre_z = g.wheel_radius + centre.z();
  body_shape.setMargin(MarginFor(body_shape.getHalfExtentsWithMargin()));
  body.setCollisionShape(&body_shape);
  body.setUserIndex(-1);
  // Pairs are found when Contacts() asks (collide() then tests whole trees), not as each
  // object is added, which tests it against all the others added before: quadratic in
  // the number of obstacles. Contacts come out sorted, so the order Bullet finds pairs in
  // does not matter.
  broadphase.m_deferedcollide = true;
  world.addCollisionObject(&body, kRobotGroup, kObstacleGroup);

  obstacles.reserve(configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const scene::ShapeConfig& shape = configs[i].shape;
    Obstacle& o = obstacles.emplace_back();
    o.shape = shape;
    o.bullet_shape = MakeObstacleShape(shape);
    o.object = std::make_unique<btCollisionObject>();
    o.object->setCollisionShape(o.bullet_shape.get());
    o.object->setUserIndex(static_cast<int>(i));
    const double yaw = shape.type == scene::ShapeType::kBox ? shape.yaw : 0.0;
    o.yaw_cos = std::cos(yaw);
    o.yaw_sin = std::sin(yaw);
    o.object->getWorldTransform().setRotation(
        btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw)));
    o.top = scene::TopHeight(shape);
    o.footprint_radius = scene::FootprintRadius(shape);
  }

  // Bullet keeps manifold points up to the contact breaking threshold apart (the smaller
  // of the two shapes' thresholds, so the body's or the global one bounds it).
  contact_skip = std::max<double>(
      gContactBreakingThreshold, body_shape.getContactBreakingThreshold(gContactBreakingThreshold));

  PlaceRobot(Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < configs.size(); ++i)
    PlaceObstacle(obstacles[i], MotionStart(configs[i].motion));
}

void CollisionWorld::Impl::PlaceRobot(const Eigen::Vector3d& pose) {
  heading_cos = std::cos(pose.z());
  heading_sin = std::sin(pose.z());
  body_centre = pose.head<2>() + body_forward * Eigen::Vector2d(heading_cos, heading_sin);
  const auto c = static_cast<btScalar>(heading_cos);
  const auto s = static_cast<btScalar>(heading_sin);
  const btMatrix3x3 basis(c, -s, 0, s, c, 0, 0, 0, 1);
  body.setWorldTransform(btTransform(basis, BtVector(body_centre.x(), body_centre.y(), body_centre_z)));
}

// Place the robot first: the bound is relative to it.
// Bullet's objects follow only when Bullet is asked (SyncBulletPose): most steps the
// lower bounds alone settle the question, and moving 10,000 objects every step was a
// tenth of the step's time.
void CollisionWorld::Impl::PlaceObstacle(Obstacle& o, const Eigen::Vector2d& xy) {
  o.xy = xy;
  o.lower_bound = LowerBound(o);
}

void CollisionWorld::Impl::SyncBulletPose(Obstacle& o) {
  btTransform transform = o.object->getWorldTransform();
  transform.setOrigin(BtVector(o.xy.x(), o.xy.y(), 0.5 * o.top));
  o.object->setWorldTransform(transform);
}

// Bullet's world holds the obstacles within contact range and no others: one farther
// cannot touch (see Contacts() in the header), and inserting every obstacle into
// Bullet's tree was a third of a 10,000-obstacle run and grew faster than the count.
// Contacts are sorted, so the order of insertion is moot, and every manifold is cleared
// before each query, so no pair carries history. Returns whether any obstacle is in range.
bool CollisionWorld::Impl::SyncMembers() {
  bool any = false;
  for (Obstacle& o : obstacles) {
    const bool wanted = WithinContactRange(o);
    if (wanted) SyncBulletPose(o);
    if (wanted && !o.in_world) world.addCollisionObject(o.object.get(), kObstacleGroup, kRobotGroup);
    if (!wanted && o.in_world) world.removeCollisionObject(o.object.get());
    o.in_world = wanted;
    any = any || wanted;
  }
  return any;
}

// Planar distance from the body's footprint rectangle to the obstacle's centre minus the
// obstacle's footprint radius. Projecting onto the ground never lengthens a segment and
// the footprint lies inside that circle, so for a separated pair this never exceeds the
// 3-D distance (when it is ≤ 0 it bounds nothing: depths are not bounded by it).
double CollisionWorld::Impl::LowerBound(const Obstacle& o) const {
  const Eigen::Vector2d local = InBodyFrame(o.xy);
  return (local.cwiseAbs() - half_footprint).cwiseMax(0.0).norm() - o.footprint_radius;
}

// A world point in the body's frame (origin at the body's centre, x forward) (m).
Eigen::Vector2d CollisionWorld::Impl::InBodyFrame(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d d = xy - body_centre;
  return {heading_cos * d.x() + heading_sin * d.y(), -heading_sin * d.x() + heading_cos * d.y()};
}

// Signed distance between the body's footprint and the obstacle's (a disc for cylinders
// and spheres, a rectangle for boxes) centred at `local` in the body frame (m).
double CollisionWorld::Impl::PlanarDistance(const Obstacle& o, const Eigen::Vector2d& local) const {
  if (o.shape.type != scene::ShapeType::kBox) return SignedDistanceToRect(local, half_footprint) - o.shape.radius;
  // Box yaw relative to the heading, from cos/sin of the difference.
  const double c = o.yaw_cos * heading_cos + o.yaw_sin * heading_sin;
  const double s = o.yaw_sin * heading_cos - o.yaw_cos * heading_sin;
  const Rect body_rect{Eigen::Vector2d::Zero(), {1, 0}, {0, 1}, half_footprint};
  const Rect box_rect{local, {c, s}, {-s, c}, 0.5 * o.shape.size.head<2>()};
  return RectRectSignedDistance(body_rect, box_rect);
}

double CollisionWorld::Impl::Clearance(const Obstacle& o) const { return PlanarDistance(o, InBodyFrame(o.xy)); }

double CollisionWorld::Impl::Distance(const Obstacle& o) const {
  const Eigen::Vector2d local = InBodyFrame(o.xy);
  if (o.shape.type == scene::ShapeType::kSphere) {
    const Eigen::Vector3d centre(local.x(), local.y(),
                                 o.shape.radius - 0.5 * (body_bottom + body_top));
    const Eigen::Vector3d half(half_footprint.x(), half_footprint.y(),
                               0.5 * (body_top - body_bottom));
    return SignedDistanceToBox(centre, half) - o.shape.radius;
  }
  // Obstacle spans [0, top]; the body [body_bottom, body_top].
  const double vertical_gap = std::max(body_bottom - o.top, 0.0);
  const double vertical_depth = std::min(body_top, o.top - body_bottom);  // lift vs. sink
  return PrismSignedDistance(PlanarDistance(o, local), vertical_gap, vertical_depth);
}

double CollisionWorld::Impl::BulletDistance(const Obstacle& o) const {
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = body.getWorldTransform();
  input.m_transformB = o.object->getWorldTransform();
  // The detector measures the cores and subtracts both margins (the margins lie inside
  // the extents), so this is the distance between the edge-rounded surfaces; EPA gives
  // the depth when the cores overlap.
  btGjkPairDetector detector(&body_shape, o.bullet_shape.get(), &simplex, &penetration);
  btPointCollector result;
  detector.getClosestPoints(input, result, nullptr);
  // No result only when EPA fails on a degenerate overlap: report touching.
  return result.m_hasResult ? static_cast<double>(result.m_distance) : 0.0;
}

bool CollisionWorld::Impl::WithinContactRange(const Obstacle& o) const {
  return o.lower_bound <= contact_skip && Distance(o) <= contact_skip;
}

// Manifolds would otherwise keep points from earlier poses (refreshed along their old
// normals); starting empty makes every point come from this step's narrowphase.
void CollisionWorld::Impl::ClearManifolds() {
  const int count = dispatcher.getNumManifolds();
  for (int m = 0; m < count; ++m) dispatcher.getManifoldByIndexInternal(m)->clearManifold();
}

// Per touching obstacle its deepest manifold point (on the obstacle), by obstacle index.
std::vector<PlantContact> CollisionWorld::Impl::CollectContacts() const {
  std::vector<PlantContact> hits;
  const int count = dispatcher.getNumManifolds();
  for (int m = 0; m < count; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool obstacle_is_a = manifold->getBody0() != &body;
    const int obstacle = (obstacle_is_a ? manifold->getBody0() : manifold->getBody1())->getUserIndex();
    std::optional<PlantContact> deepest;
    double depth = 0.0;  // distance of the deepest point (m), ≤ 0
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() > 0 || (deepest && pt.getDistance() >= depth)) continue;
      depth = pt.getDistance();
      const btVector3& at = obstacle_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB();
      deepest = PlantContact{obstacle, -1, Eigen::Vector3d(at.x(), at.y(), at.z()), std::nullopt};
    }
    if (deepest) hits.push_back(*deepest);
  }
  // One manifold per pair; sorted, so that the order Bullet found the pairs in is moot.
  std::sort(hits.begin(), hits.end(),
            [](const PlantContact& a, const PlantContact& b) { return a.obstacle < b.obstacle; });
  return hits;
}

CollisionWorld::CollisionWorld(const scene::RobotConfig& robot,
                               const std::vector<scene::ObstacleConfig>& obstacles,
                               std::optional<config::ValidationProof> proof) {
  // Checked before Bullet sees anything, so a throw leaves nothing half-built.
  if (!proof) {
    config::ThrowIfIssue("CollisionWorld", scene::ValidateRobot(robot));
    config::ThrowIfIssue("CollisionWorld", scene::ValidateObstacles(obstacles));
  }
  impl_ = std::make_unique<Impl>(robot, obstacles);
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::SetPoses(const Eigen::Vector3d& robot_pose,
                              const std::vector<Eigen::Vector2d>& obstacle_xy) {
  if (obstacle_xy.size() != impl_->obstacles.size()) {
    throw std::invalid_argument("CollisionWorld::SetPoses: " + std::to_string(obstacle_xy.size()) +
                                " positions for " + std::to_string(impl_->obstacles.size()) +
                                " obstacles");
  }
  impl_->PlaceRobot(robot_pose);
  for (std::size_t i = 0; i < obstacle_xy.size(); ++i) {
    impl_->PlaceObstacle(impl_->obstacles[i], obstacle_xy[i]);
  }
}

std::vector<PlantContact> CollisionWorld::Contacts() {
  if (!impl_->SyncMembers()) return {};  // nothing in range: Bullet has nothing to tell
  impl_->ClearManifolds();
  impl_->world.performDiscreteCollisionDetection();  // updates the AABBs first
  return impl_->CollectContacts();
}

double CollisionWorld::Distance(int obstacle) const {
  if (obstacle < 0 || obstacle >= obstacle_count()) {
    throw std::out_of_range("CollisionWorld::Distance: no obstacle " + std::to_string(obstacle));
  }
  return impl_->Distance(impl_->obstacles[obstacle]);
}

double CollisionWorld::Clearance(int obstacle) const {
  if (obstacle < 0 || obstacle >= obstacle_count()) {
    throw std::out_of_range("CollisionWorld::Clearance: no obstacle " + std::to_string(obstacle));
  }
  return impl_->Clearance(impl_->obstacles[obstacle]);
}

double CollisionWorld::BulletDistance(int obstacle) const {
  if (obstacle < 0 || obstacle >= obstacle_count()) {
    throw std::out_of_range("CollisionWorld::BulletDistance: no obstacle " +
                            std::to_string(obstacle));
  }
  impl_->SyncBulletPose(impl_->obstacles[obstacle]);
  return impl_->BulletDistance(impl_->obstacles[obstacle]);
}

double CollisionWorld::MinClearance(double current_min) const {
  double best = current_min;
  for (const auto& o : impl_->obstacles) {
    if (o.lower_bound > 0 && o.lower_bound >= best + kSkipSlack) continue;
    best = std::min(best, impl_->Clearance(o));
  }
  return best;
}

int CollisionWorld::obstacle_count() const { return static_cast<int>(impl_->obstacles.size()); }

}  // namespace testbed::engine
