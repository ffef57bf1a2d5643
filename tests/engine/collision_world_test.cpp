// CollisionWorld against hand-derived distances: cylinders, boxes and spheres around the
// robot's body box, Bullet's contacts and distances vs. Distance(), the rear overhang and
// MinClearance's skip.
#include "engine/collision_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace testbed::engine {
namespace {

constexpr double kPi = std::numbers::pi;

// Obstacles need names, unique within a world: each helper call makes a new one.
scene::ObstacleConfig Named() {
  static int count = 0;
  scene::ObstacleConfig o;
  o.name = "o" + std::to_string(++count);
  return o;
}

scene::ObstacleConfig Cylinder(double radius, double height = 1.0) {
  scene::ObstacleConfig o = Named();
  o.shape.type = scene::ShapeType::kCylinder;
  o.shape.radius = radius;
  o.shape.height = height;
  return o;
}

scene::ObstacleConfig Box(const Eigen::Vector3d& size, double yaw) {
  scene::ObstacleConfig o = Named();
  o.shape.type = scene::ShapeType::kBox;
  o.shape.size = size;
  o.shape.yaw = yaw;
  return o;
}

scene::ObstacleConfig Sphere(double radius) {
  scene::ObstacleConfig o = Named();
  o.shape.type = scene::ShapeType::kSphere;
  o.shape.radius = radius;
  return o;
}

// The obstacles Contacts() reports, by index.
std::vector<int> Hits(CollisionWorld& world) {
  std::vector<int> hits;
  for (const PlantContact& c : world.Contacts()) hits.push_back(c.obstacle);
  return hits;
}

// Default robot: body 0.7 × 0.45 × 0.2 m, rear overhang 0.1 m, bottom at z = 0.08 m.
const scene::RobotConfig kRobot;

Eigen::Vector2d BodyCentre(const scene::RobotConfig& robot, const Eigen::Vector3d& pose) {
  const double forward = robot.body.length / 2 - robot.body.rear_overhang;
  return pose.head<2>() + forward * Eigen::Vector2d(std::cos(pose.z()), std::sin(pose.z()));
}

// World point at `local` (m) in the body frame (origin at the body centre).
Eigen::Vector2d FromBody(const scene::RobotConfig& robot, const Eigen::Vector3d& pose,
                         const Eigen::Vector2d& local) {
  const double c = std::cos(pose.z()), s = std::sin(pose.z());
  return BodyCentre(robot, pose) +
         Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

// Planar distance from a body-frame point to the body's footprint rectangle (m).
double ToFootprint(const scene::RobotConfig& robot, const Eigen::Vector2d& local) {
  const double qx = std::max(std::abs(local.x()) - robot.body.length / 2, 0.0);
  const double qy = std::max(std::abs(local.y()) - robot.body.width / 2, 0.0);
  return std::hypot(qx, qy);
}

TEST(CollisionWorldTest, CylinderOneMetreAheadOfTheFrontFace) {
  CollisionWorld world(kRobot, {Cylinder(0.25)});
  // Front face at x = 0.7 − 0.1 = 0.6 m; centre 1.0 m ahead of it.
  world.SetPoses(Eigen::Vector3d::Zero(), {Eigen::Vector2d(1.6, 0.0)});
  EXPECT_NEAR(world.Distance(0), 0.75, 1e-12);
  EXPECT_NEAR(world.BulletDistance(0), 0.75, 1e-4);
  EXPECT_TRUE(Hits(world).empty());
}

// The cylinder (z ∈ [0, 1] m) spans the body's height (z ∈ [0.08, 0.28] m), so the 3-D
// distance is the planar one: footprint rectangle to centre, minus the radius.
TEST(CollisionWorldTest, CylinderClearanceMatchesAnalyticForPosesAndYaws) {
  const double radius = 0.25;
  CollisionWorld world(kRobot, {Cylinder(radius)});
  const std::vector<Eigen::Vector3d> poses = {
      {0.0, 0.0, 0.0}, {1.5, -2.0, 0.7}, {-3.0, 4.0, -2.4}, {7.0, 7.0, kPi}, {0.3, 0.2, 1.9}};
  const std::vector<Eigen::Vector2d> locals = {{1.0, 0.0},     // ahead
                                               {-0.9, 0.05},   // behind
                                               {0.1, 0.8},     // left
                                               {-0.2, -0.6},   // right
                                               {0.7, 0.55},    // off the front-left corner
                                               {-0.5, -0.45},  // off the rear-right corner
                                               {0.36, 0.0}};   // 1 cm from the front face
  for (const auto& pose : poses) {
    for (const auto& local : locals) {
      world.SetPoses(pose, {FromBody(kRobot, pose, local)});
      const double expected = ToFootprint(kRobot, local) - radius;
      EXPECT_NEAR(world.Distance(0), expected, 1e-9)
          << "pose " << pose.transpose() << " local " << local.transpose();
      // Bullet's float GJK reads high near the vertical edges (see the header).
      EXPECT_NEAR(world.BulletDistance(0), expected, 2e-3)
          << "pose " << pose.transpose() << " local " << local.transpose();
      EXPECT_DOUBLE_EQ(world.MinClearance(std::numeric_limits<double>::infinity()),
                       world.Distance(0));
    }
  }
}

TEST(CollisionWorldTest, OverlappingCylinderIsAContactWithNegativeDistance) {
  CollisionWorld world(kRobot, {Cylinder(0.25)});
  const Eigen::Vector3d pose(1.0, 2.0, 0.4);
  // 5 cm into the left side.
  world.SetPoses(pose, {FromBody(kRobot, pose, {0.0, 0.225 + 0.25 - 0.05})});
  EXPECT_EQ(Hits(world), std::vector<int>{0});
  EXPECT_NEAR(world.Distance(0), -0.05, 1e-9);
  EXPECT_NEAR(world.BulletDistance(0), -0.05, 1e-3);
}

TEST(CollisionWorldTest, JustSeparatedCylinderIsNotAContact) {
  CollisionWorld world(kRobot, {Cylinder(0.25)});
  const Eigen::Vector3d pose(-1.0, 0.5, -1.1);
  const Eigen::Vector2d touching = FromBody(kRobot, pose, {0.35 + 0.25 - 0.002, 0.0});
  const Eigen::Vector2d gap_1cm = FromBody(kRobot, pose, {0.35 + 0.25 + 0.01, 0.0});
  world.SetPoses(pose, {touching});
  ASSERT_EQ(Hits(world), std::vector<int>{0});
  // Moving away 1 cm must clear the contact (no stale manifold point survives).
  world.SetPoses(pose, {gap_1cm});
  EXPECT_TRUE(Hits(world).empty());
  EXPECT_NEAR(world.Distance(0), 0.01, 1e-9);
}

TEST(CollisionWorldTest, BoxObstacleFacesAndRotatedCorner) {
  const Eigen::Vector3d size(0.4, 0.6, 0.5);
  CollisionWorld aligned(kRobot, {Box(size, 0.0)});
  aligned.SetPoses(Eigen::Vector3d::Zero(), {Eigen::Vector2d(0.6 + 0.3 + 0.2, 0.0)});
  EXPECT_NEAR(aligned.Distance(0), 0.3, 1e-9);

  // Yawed 45°: its vertical edge reaches (0.2 + 0.3)/√2 m towards the robot.
  CollisionWorld rotated(kRobot, {Box(size, kPi / 4)});
  const double reach = (0.2 + 0.3) / std::sqrt(2.0);
  rotated.SetPoses(Eigen::Vector3d::Zero(), {Eigen::Vector2d(0.6 + 0.2 + reach, 0.0)});
  EXPECT_NEAR(rotated.Distance(0), 0.2, 1e-9);
  EXPECT_NEAR(rotated.BulletDistance(0), 0.2, 1e-3);
  EXPECT_TRUE(Hits(rotated).empty());

  // Robot yawed π/4 too: faces parallel, 3 cm apart.
  rotated.SetPoses(
      Eigen::Vector3d(0.0, 0.0, kPi / 4),
      {FromBody(kRobot, Eigen::Vector3d(0.0, 0.0, kPi / 4), {0.35 + 0.2 + 0.03, 0.0})});
  EXPECT_NEAR(rotated.Distance(0), 0.03, 1e-9);
}

TEST(CollisionWorldTest, BoxObstacleContactAndSeparation) {
  CollisionWorld world(kRobot, {Box({0.4, 0.6, 0.5}, 0.3)});
  // The robot's yaw equals the box's, so the faces are parallel and gaps are exact.
  const Eigen::Vector3d yawed(2.0, -1.0, 0.3);
  world.SetPoses(yawed, {FromBody(kRobot, yawed, {0.35 + 0.2 - 0.03, 0.0})});
  EXPECT_EQ(Hits(world), std::vector<int>{0});
  EXPECT_NEAR(world.Distance(0), -0.03, 1e-9);
  EXPECT_NEAR(world.BulletDistance(0), -0.03, 1e-3);
  world.SetPoses(yawed, {FromBody(kRobot, yawed, {0.35 + 0.2 + 0.01, 0.0})});
  EXPECT_TRUE(Hits(world).empty());
  EXPECT_NEAR(world.Distance(0), 0.01, 1e-9);
  // Diagonal: the box's corner (−0.2, −0.3) sits 3 cm, 4 cm off the body's (0.35, 0.225).
  world.SetPoses(yawed, {FromBody(kRobot, yawed, {0.35 + 0.03 + 0.2, 0.225 + 0.04 + 0.3})});
  EXPECT_NEAR(world.Distance(0), 0.05, 1e-9);
  EXPECT_TRUE(Hits(world).empty());
}

TEST(CollisionWorldTest, SphereBesideAndUnderTheBody) {
  // r = 0.2: centre at z = 0.2, inside the body's height band, so planar distance.
  CollisionWorld beside(kRobot, {Sphere(0.2)});
  const Eigen::Vector3d pose(0.0, 0.0, 0.9);
  beside.SetPoses(pose, {FromBody(kRobot, pose, {0.0, -(0.225 + 0.2 + 0.15)})});
  EXPECT_NEAR(beside.Distance(0), 0.15, 1e-9);
  EXPECT_NEAR(beside.BulletDistance(0), 0.15, 1e-4);
  beside.SetPoses(pose, {FromBody(kRobot, pose, {0.0, -(0.225 + 0.2 - 0.04)})});
  EXPECT_EQ(Hits(beside), std::vector<int>{0});
  EXPECT_NEAR(beside.Distance(0), -0.04, 1e-9);

  // r = 0.03: top at 0.06 m, under the body's bottom at 0.08 m: 2 cm, no contact.
  CollisionWorld under(kRobot, {Sphere(0.03)});
  under.SetPoses(pose, {BodyCentre(kRobot, pose)});
  EXPECT_NEAR(under.Distance(0), 0.02, 1e-9);
  EXPECT_NEAR(under.BulletDistance(0), 0.02, 1e-4);
  EXPECT_TRUE(Hits(under).empty());
}

TEST(CollisionWorldTest, LowObstaclesCombineVerticalAndPlanarGaps) {
  // A 5 cm stump ends 3 cm below the body's bottom (0.08 m).
  CollisionWorld stump(kRobot, {Cylinder(0.1, 0.05)});
  const Eigen::Vector3d pose(0.5, -0.5, 2.0);
  stump.SetPoses(pose, {FromBody(kRobot, pose, {0.35 + 0.1 + 0.04, 0.0})});
  EXPECT_NEAR(stump.Distance(0), 0.05, 1e-9);  // hypot(4 cm, 3 cm)
  EXPECT_NEAR(stump.BulletDistance(0), 0.05, 1e-3);
  stump.SetPoses(pose, {FromBody(kRobot, pose, {0.2, 0.1})});  // right underneath
  EXPECT_NEAR(stump.Distance(0), 0.03, 1e-9);
  EXPECT_TRUE(Hits(stump).empty());

  // A 10 cm slab reaches 2 cm into the body from below: lifting the body is cheapest.
  CollisionWorld slab(kRobot, {Box({2.0, 2.0, 0.1}, 0.3)});
  slab.SetPoses(pose, {BodyCentre(kRobot, pose)});
  EXPECT_NEAR(slab.Distance(0), -0.02, 1e-9);
  EXPECT_EQ(Hits(slab), std::vector<int>{0});
}

TEST(CollisionWorldTest, ContactsReturnTheOverlappingIndices) {
  CollisionWorld world(kRobot,
                       {Cylinder(0.25), Box({0.5, 0.5, 1.0}, 0.0), Sphere(0.2), Cylinder(0.1)});
  const Eigen::Vector3d pose(0.0, 0.0, 0.0);
  world.SetPoses(pose, {FromBody(kRobot, pose, {0.5, 0.0}),     // front, overlaps
                        FromBody(kRobot, pose, {0.0, 3.0}),     // far left
                        FromBody(kRobot, pose, {-0.5, -0.3}),   // rear-right, overlaps
                        FromBody(kRobot, pose, {0.0, -0.4})});  // right, 7.5 cm gap
  EXPECT_EQ(Hits(world), (std::vector<int>{0, 2}));
  world.SetPoses(pose, {FromBody(kRobot, pose, {0.7, 0.0}), FromBody(kRobot, pose, {0.0, 0.4}),
                        FromBody(kRobot, pose, {-0.5, -0.3}), FromBody(kRobot, pose, {0.0, -0.3})});
  EXPECT_EQ(Hits(world), (std::vector<int>{1, 2, 3}));
}

TEST(CollisionWorldTest, RearOverhangIsPartOfTheBody) {
  // A thin post 2 cm behind the rear axle is inside the 10 cm overhang.
  const Eigen::Vector2d post(-0.02 - 0.05, 0.0);
  CollisionWorld with_overhang(kRobot, {Cylinder(0.05)});
  with_overhang.SetPoses(Eigen::Vector3d::Zero(), {post});
  EXPECT_EQ(Hits(with_overhang), std::vector<int>{0});
  EXPECT_NEAR(with_overhang.Distance(0), -0.08, 1e-9);

  scene::RobotConfig flush = kRobot;
  flush.body.rear_overhang = 0.0;
  CollisionWorld without_overhang(flush, {Cylinder(0.05)});
  without_overhang.SetPoses(Eigen::Vector3d::Zero(), {post});
  EXPECT_TRUE(Hits(without_overhang).empty());
  EXPECT_NEAR(without_overhang.Distance(0), 0.02, 1e-9);
}

std::vector<scene::ObstacleConfig> MixedObstacles() {
  return {Cylinder(0.25), Box({0.3, 0.8, 0.4}, 0.6), Sphere(0.15)};
}

TEST(CollisionWorldTest, MinClearanceEqualsBruteForceMinimum) {
  CollisionWorld world(kRobot, MixedObstacles());
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> running(0.0, 2.0);
  double run_min = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d pose(coord(rng) / 3, coord(rng) / 3, angle(rng));
    world.SetPoses(pose,
                   {{coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}});
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i < world.obstacle_count(); ++i) brute = std::min(brute, world.Clearance(i));
    const double given = running(rng);
    EXPECT_EQ(world.MinClearance(given), std::min(given, brute)) << "trial " << trial;
    EXPECT_EQ(world.MinClearance(run_min), std::min(run_min, brute)) << "trial " << trial;
    run_min = std::min(run_min, brute);
  }
}

// Bullet's GJK/EPA distance matches the closed form to its float/early-stop accuracy.
TEST(CollisionWorldTest, BulletDistanceAgreesWithDistance) {
  CollisionWorld world(kRobot, MixedObstacles());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> near(-1.2, 1.2);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  double worst_gap = 0.0, worst_depth = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d pose(near(rng), near(rng), angle(rng));
    world.SetPoses(pose, {{near(rng), near(rng)}, {near(rng), near(rng)}, {near(rng), near(rng)}});
    for (int i = 0; i < world.obstacle_count(); ++i) {
      const double d = world.Distance(i), bullet = world.BulletDistance(i);
      double& worst = d > 0 ? worst_gap : worst_depth;
      worst = std::max(worst, std::abs(bullet - d));
    }
  }
  EXPECT_LT(worst_gap, 2e-3);
  EXPECT_LT(worst_depth, 3e-3);
}

// Contacts() and Distance() describe the same geometry (away from exact touching).
TEST(CollisionWorldTest, ContactsAgreeWithDistanceSign) {
  CollisionWorld world(kRobot, MixedObstacles());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> near(-0.9, 0.9);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int contacts_seen = 0, separations_seen = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d pose(near(rng), near(rng), angle(rng));
    world.SetPoses(pose, {{near(rng), near(rng)}, {near(rng), near(rng)}, {near(rng), near(rng)}});
    const std::vector<int> hits = Hits(world);
    for (int i = 0; i < world.obstacle_count(); ++i) {
      const double d = world.Distance(i);
      // Bullet's float GJK misses cylinder overlaps up to ~1.1 mm (see the header).
      if (std::abs(d) < 1.5e-3) continue;
      const bool hit = std::find(hits.begin(), hits.end(), i) != hits.end();
      EXPECT_EQ(hit, d < 0) << "trial " << trial << " obstacle " << i << " distance " << d;
      (hit ? contacts_seen : separations_seen)++;
    }
  }
  // The sample must exercise both outcomes for the check to mean anything.
  EXPECT_GT(contacts_seen, 100);
  EXPECT_GT(separations_seen, 100);
}

// A jittering walk in and out of contact: Bullet's manifolds keep points from earlier
// poses unless emptied, which showed up here as contacts at 3–7 mm separation.
TEST(CollisionWorldTest, ContactsForgetEarlierPoses) {
  CollisionWorld world(kRobot, MixedObstacles());
  std::mt19937 rng(9);
  std::normal_distribution<double> step(0.0, 0.003);
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> xy = {{0.7, 0.0}, {0.0, 0.7}, {-0.5, -0.4}};
  int contacts_seen = 0;
  for (int t = 0; t < 30000; ++t) {
    pose += Eigen::Vector3d(step(rng), step(rng), 3 * step(rng));
    for (auto& p : xy) {
      p += Eigen::Vector2d(step(rng), step(rng));
      // Keep each obstacle within 1 m of the robot in x and y.
      p = pose.head<2>() + (p - pose.head<2>()).cwiseMax(-1.0).cwiseMin(1.0);
    }
    world.SetPoses(pose, xy);
    const std::vector<int> hits = Hits(world);
    contacts_seen += static_cast<int>(hits.size());
    for (int i = 0; i < world.obstacle_count(); ++i) {
      const double d = world.Distance(i);
      if (std::abs(d) < 1.5e-3) continue;
      const bool hit = std::find(hits.begin(), hits.end(), i) != hits.end();
      ASSERT_EQ(hit, d < 0) << "step " << t << " obstacle " << i << " distance " << d;
    }
  }
  EXPECT_GT(contacts_seen, 1000);
}

// Bullet's world holds only the obstacles within contact range: one that leaves and
// comes back, and one that starts far away, are contacts whenever they overlap.
TEST(CollisionWorldTest, ObstaclesMovingInAndOutOfRangeAreContactsWhenTheyOverlap) {
  std::vector<scene::ObstacleConfig> obstacles;
  for (int i = 0; i < 3; ++i) obstacles.push_back(Cylinder(0.2));
  CollisionWorld world(kRobot, obstacles);
  const Eigen::Vector3d pose = Eigen::Vector3d::Zero();
  const Eigen::Vector2d inside = BodyCentre(kRobot, pose), far(50.0, 50.0);
  const std::vector<std::vector<Eigen::Vector2d>> sequence = {
      {far, far, far}, {inside, far, far}, {far, inside, far}, {inside, inside, far},
      {far, far, inside}, {inside, far, inside}, {far, far, far}, {inside, inside, inside}};
  for (const auto& xy : sequence) {
    world.SetPoses(pose, xy);
    std::vector<int> expected;
    for (int i = 0; i < 3; ++i) {
      if (xy[i] == inside) expected.push_back(i);
    }
    EXPECT_EQ(Hits(world), expected);
  }
}

// The clearance is the footprints' signed distance in the plane: a post centred on the
// body's centre is as deep as the smaller half-extent of the body plus its radius (the
// 3-D distance stops at the body's top height, where lifting the body would free it).
TEST(CollisionWorldTest, APostOnTheBodysCentreIsAsDeepAsTheHalfWidthPlusItsRadius) {
  const double radius = 0.3;
  CollisionWorld world(kRobot, {Cylinder(radius)});
  for (const Eigen::Vector3d& pose : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, -1, 2.2)}) {
    world.SetPoses(pose, {BodyCentre(kRobot, pose)});
    const double expected = -(std::min(kRobot.body.length, kRobot.body.width) / 2 + radius);
    EXPECT_NEAR(world.Clearance(0), expected, 1e-12);
    EXPECT_NEAR(world.Distance(0), -(kRobot.wheel_radius + kRobot.body.height), 1e-12);  // lift it out
    EXPECT_DOUBLE_EQ(world.MinClearance(std::numeric_limits<double>::infinity()), world.Clearance(0));
    EXPECT_EQ(Hits(world), std::vector<int>{0});
  }
}

// Boxes at angles against the separating-axis answer worked by hand: a 0.2 m square on
// the body's centre turned 45° overlaps least across the body's width (0.225 + 0.1·√2);
// beside the body, its corner comes 0.1·√2 closer than its centre.
TEST(CollisionWorldTest, BoxClearanceAtAnglesIsThePlanarSeparatingAxisDistance) {
  const double half_diagonal = 0.1 * std::sqrt(2.0);
  CollisionWorld turned(kRobot, {Box({0.2, 0.2, 1.0}, kPi / 4)});
  turned.SetPoses(Eigen::Vector3d::Zero(), {BodyCentre(kRobot, Eigen::Vector3d::Zero())});
  EXPECT_NEAR(turned.Clearance(0), -(0.225 + half_diagonal), 1e-12);
  turned.SetPoses(Eigen::Vector3d::Zero(), {FromBody(kRobot, Eigen::Vector3d::Zero(), {0.0, 0.225 + 0.3})});
  EXPECT_NEAR(turned.Clearance(0), 0.3 - half_diagonal, 1e-12);
  // The robot turned by the same angle sees the square face on: centre 0.3 m beyond the
  // side, face 0.1 m closer.
  const Eigen::Vector3d pose(0.0, 0.0, kPi / 4);
  turned.SetPoses(pose, {FromBody(kRobot, pose, {0.0, 0.225 + 0.3})});
  EXPECT_NEAR(turned.Clearance(0), 0.2, 1e-12);
  turned.SetPoses(pose, {FromBody(kRobot, pose, {0.0, 0.225 + 0.05})});
  EXPECT_NEAR(turned.Clearance(0), -0.05, 1e-12);
}

// Documented: an obstacle lower than the body's underside overlaps the footprint in the
// plane without a contact.
TEST(CollisionWorldTest, ASmallSphereUnderTheBodyHasANegativeClearanceAndNoContact) {
  CollisionWorld under(kRobot, {Sphere(0.03)});
  under.SetPoses(Eigen::Vector3d::Zero(), {BodyCentre(kRobot, Eigen::Vector3d::Zero())});
  EXPECT_NEAR(under.Clearance(0), -(0.225 + 0.03), 1e-12);
  EXPECT_GT(under.Distance(0), 0.0);
  EXPECT_TRUE(Hits(under).empty());
}

// Each contact carries its deepest point, on the obstacle: within the post's footprint
// (Bullet's margin aside) and its height, on the side facing the robot.
TEST(CollisionWorldTest, AContactCarriesAPointOnTheObstacle) {
  const double radius = 0.25;
  CollisionWorld world(kRobot, {Cylinder(radius)});
  const Eigen::Vector3d pose(1.0, 2.0, 0.4);
  const Eigen::Vector2d centre = FromBody(kRobot, pose, {0.0, 0.225 + radius - 0.05});
  world.SetPoses(pose, {centre});
  const std::vector<PlantContact> contacts = world.Contacts();
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].robot_part, -1);
  EXPECT_FALSE(contacts[0].impulse);
  const Eigen::Vector3d p = contacts[0].point;
  EXPECT_LE((p.head<2>() - centre).norm(), radius + 1e-3);
  EXPECT_GE(p.z(), -1e-3);
  EXPECT_LE(p.z(), 1.0 + 1e-3);
  EXPECT_LT((p.head<2>() - BodyCentre(kRobot, pose)).norm(), (centre - BodyCentre(kRobot, pose)).norm());
}

TEST(CollisionWorldTest, RejectsBadInput) {
  CollisionWorld world(kRobot, MixedObstacles());
  EXPECT_EQ(world.obstacle_count(), 3);
  EXPECT_THROW(world.SetPoses(Eigen::Vector3d::Zero(), {{0.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW((void)world.Distance(3), std::out_of_range);
  EXPECT_THROW((void)world.Distance(-1), std::out_of_range);
  EXPECT_THROW((void)world.BulletDistance(3), std::out_of_range);
  EXPECT_THROW(CollisionWorld(kRobot, {Cylinder(0.0)}), config::ConfigError);
  EXPECT_THROW(CollisionWorld(kRobot, {Box({0.5, 0.0, 1.0}, 0.0)}), config::ConfigError);
  scene::ObstacleConfig twin = Cylinder(0.1);
  EXPECT_THROW(CollisionWorld(kRobot, {twin, twin}), config::ConfigError);  // same name twice
  scene::RobotConfig flat = kRobot;
  flat.body.height = 0.0;
  try {
    CollisionWorld world_of_flat(flat, {});
    ADD_FAILURE() << "a flat body was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.issue().key(), "robot.body.height");
    EXPECT_STREQ(e.what(), "CollisionWorld: robot.body.height: must be > 0 m, found 0 m");
  }
}

}  // namespace
}  // namespace testbed::engine
