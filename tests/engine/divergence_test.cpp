// Divergence: a run whose robot or obstacle leaves any meaningful range stops there with
// a numerical failure, and nothing it wrote holds NaN or inf.
#include "engine/divergence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/simulation.h"
#include "scene/scene_loader.h"

namespace testbed::engine {
namespace {

using controllers::StateVector;

TEST(Divergence, RobotStateLimits) {
  StateVector s;
  s << 1, 2, 0.1, 1.5, 0.2;
  EXPECT_FALSE(RobotDivergence(s, 2.0));
  s[controllers::kV] = 2.0 * kDivergedSpeedFactor * 1.0001;
  EXPECT_NE(RobotDivergence(s, 2.0).value_or("").find("speed"), std::string::npos);
  s[controllers::kV] = 1.5;
  s[controllers::kY] = -1.1 * kDivergedPosition;
  EXPECT_NE(RobotDivergence(s, 2.0).value_or("").find("beyond"), std::string::npos);
  s[controllers::kY] = 0;
  s[controllers::kTheta] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(RobotDivergence(s, 2.0).value_or(""), "non-finite plant state");
}

TEST(Divergence, ObstacleLimits) {
  std::vector<scene::ObstacleConfig> obstacles(2);
  obstacles[0].name = "a";
  obstacles[1].name = "b";
  EXPECT_FALSE(ObstacleDivergence({{0, 0}, {1e5, -1e5}}, obstacles));
  EXPECT_NE(ObstacleDivergence({{0, 0}, {2e6, 0}}, obstacles).value_or("").find("obstacle 'b'"), std::string::npos);
  EXPECT_NE(ObstacleDivergence({{std::numeric_limits<double>::infinity(), 0}, {0, 0}}, obstacles)
                .value_or("")
                .find("non-finite"),
            std::string::npos);
}

// An obstacle accelerating at the largest rate a scene allows leaves 1e6 m after
// sqrt(2·1e6 / 1e3) ≈ 44.7 s: the run stops there, reports why, and holds only finite
// numbers.
TEST(Divergence, ARunStopsWhereAnObstacleDiverges) {
  const scene::Scene scene = scene::LoadSceneFromString(
      "name: runaway\nduration: 60\ndt: 0.01\ncontrol_period: 0.01\n"
      "start: {x: 0, y: 0}\ngoal: {x: 5, y: 0}\ncontroller: {type: lqr}\n"
      "obstacles:\n  - name: rocket\n"
      "    motion: {type: constant_acceleration, start: [0, 50], acceleration: [1000, 0]}\n",
      "runaway.yaml");
  const RunResult r = RunScene(scene);
  ASSERT_TRUE(r.metrics.numerical_failure);
  EXPECT_NE(r.metrics.numerical_failure->find("obstacle 'rocket'"), std::string::npos)
      << *r.metrics.numerical_failure;
  EXPECT_TRUE(r.metrics.stopped_early);
  EXPECT_NEAR(r.metrics.simulated_time, std::sqrt(2 * kDivergedPosition / 1e3), 0.05);
  for (const ControlSample& sample : r.trajectory) {
    ASSERT_TRUE(sample.state.allFinite()) << sample.time;
    for (const Eigen::Vector2d& o : sample.obstacles) ASSERT_TRUE(o.allFinite()) << sample.time;
  }
}

}  // namespace
}  // namespace testbed::engine
