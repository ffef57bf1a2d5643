// The default area of the route figure and the top-down video: the robot's whole path,
// start and goal, the obstacles only until the robot first reached the goal, 10% of the
// larger side all round; diverged points left out.
#include "scene/view_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scene/robot_config.h"

namespace testbed::scene {
namespace {

Scene OneObstacle() {
  Scene s;
  s.start = controllers::StateVector(0, 0, 0, 0, 0);
  s.goal.position = {4, 0};
  s.goal.tolerance = 0.1;
  ObstacleConfig o;
  o.name = "walker";
  o.shape.radius = 0.25;
  s.obstacles.push_back(o);
  return s;
}

// The body's farthest corner from the rear axle (0.7 × 0.45 m, 0.1 m behind it): 0.64 m.
double BodyReach(const Scene& s) {
  const controllers::RobotGeometry g = GeometryOf(s.robot);
  return std::hypot(g.body_length - g.body_rear_overhang, g.body_width / 2);
}

TEST(ViewRegion, ObstaclesCountOnlyUntilTheRobotFirstReachedTheGoal) {
  const Scene s = OneObstacle();
  ViewRegion view(s, 5.0);
  view.Add(0.0, {0, 0}, {{2, 1}});
  view.Add(5.0, {4, 0}, {{2, 3}});   // at the reach time: counted
  view.Add(9.0, {4, 0}, {{2, 18}});  // walked on afterwards: left out
  const Eigen::Vector4d r = view.Region();
  const double reach = BodyReach(s);
  // Unmargined: x from −reach to 4 + reach, y from −reach to 3.25 (the walker at 3 m).
  const double x0 = -reach, x1 = 4 + reach, y0 = -reach, y1 = 3.25;
  const double margin = 0.1 * std::max(x1 - x0, y1 - y0);
  EXPECT_NEAR(r[0], x0 - margin, 1e-12);
  EXPECT_NEAR(r[1], x1 + margin, 1e-12);
  EXPECT_NEAR(r[2], y0 - margin, 1e-12);
  EXPECT_NEAR(r[3], y1 + margin, 1e-12);

  ViewRegion never(s, std::nullopt);  // never reached: the whole run
  never.Add(9.0, {4, 0}, {{2, 18}});
  EXPECT_GT(never.Region()[3], 18.25);
}

TEST(ViewRegion, TheRobotsPathCountsAfterTheReachAndDivergedPointsDoNot) {
  const Scene s = OneObstacle();
  ViewRegion view(s, 1.0);
  view.Add(2.0, {6, 0}, {});
  view.Add(3.0, {std::numeric_limits<double>::quiet_NaN(), 0}, {});
  view.Add(4.0, {1e30, 0}, {});
  const Eigen::Vector4d r = view.Region();
  EXPECT_TRUE(r.allFinite());
  EXPECT_GT(r[1], 6 + BodyReach(s));
  EXPECT_LT(r[1], 8.0);
}

}  // namespace
}  // namespace testbed::scene
