// metrics.json: the sensing block appears only with a sensing block in the scene (older
// files stay byte for byte as they were) and says what the run's metrics hold.
#include "outputs/metrics_json.h"

#include <gtest/gtest.h>

#include "engine/simulation.h"

namespace testbed::outputs {
namespace {

scene::Scene OneObstacle() {
  scene::Scene scene;
  scene.name = "json";
  scene.duration = 2.0;
  scene.goal.position = {4, 0};
  scene::ObstacleConfig o;
  o.name = "o";
  o.motion = scene::FixedMotion{{2, 1}};
  scene.obstacles.push_back(o);
  return scene;
}

TEST(MetricsJson, TheSensingBlockComesOnlyWithSensing) {
  scene::Scene scene = OneObstacle();
  EXPECT_FALSE(MetricsJson(scene, engine::RunScene(scene).metrics).contains("sensing"));
  scene.sensing.obstacles.dropout = 0.5;
  scene.sensing.obstacles.position_std = 0.2;
  scene.sensing.state.noise_std[2] = 0.01;
  const engine::RunMetrics m = engine::RunScene(scene).metrics;
  ASSERT_TRUE(m.sensing);
  const nlohmann::ordered_json j = MetricsJson(scene, m)["sensing"];
  EXPECT_EQ(j["obstacle_measurements"], m.control_steps);
  EXPECT_EQ(j["dropped"], m.sensing->dropped);
  EXPECT_GT(m.sensing->dropped, 0);
  EXPECT_GT(j["held_pairs"].get<long>() + j["absent_pairs"].get<long>(), 0);
  EXPECT_EQ(j["obstacle_position_error"]["rms"], m.sensing->position_error_rms);
  EXPECT_GT(m.sensing->position_error_rms, 0.1);
  EXPECT_EQ(j["state_error"]["rms"][2], m.sensing->state_error_rms[2]);
  EXPECT_EQ(j["state_error"]["rms"][0], 0.0);  // no noise on x
  // Nothing ever shown: the obstacle errors are null, not a perfect 0.
  scene.sensing.obstacles.range = 0.5;
  const nlohmann::ordered_json blind = MetricsJson(scene, engine::RunScene(scene).metrics)["sensing"];
  EXPECT_EQ(blind["shown_pairs"], 0);
  EXPECT_TRUE(blind["obstacle_position_error"]["rms"].is_null());
  EXPECT_TRUE(blind["obstacle_velocity_error"]["max"].is_null());
}

}  // namespace
}  // namespace testbed::outputs
