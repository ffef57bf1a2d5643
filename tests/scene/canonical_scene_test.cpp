// The canonical scene: loading it gives the same scene (every repository scene and one
// with every key set round-trip to the same text and hash), and it spells out defaults.
#include "scene/canonical_scene.h"

#include <gtest/gtest.h>

#include "tests/test_files.h"

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene_loader.h"

namespace testbed::scene {
namespace {

std::vector<std::filesystem::path> RepositoryScenes() {
  return testing_files::RepositoryYaml(TESTBED_SOURCE_DIR, false);
}

void ExpectRoundTrip(const Scene& scene, const std::string& what) {
  const std::string text = CanonicalSceneYaml(scene);
  const Scene again = LoadSceneFromString(text, "canonical.yaml");
  EXPECT_EQ(CanonicalSceneYaml(again), text) << what;
  EXPECT_EQ(SceneHash(again), SceneHash(scene)) << what;
}

TEST(CanonicalScene, EveryRepositorySceneRoundTrips) {
  const std::vector<std::filesystem::path> files = RepositoryScenes();
  ASSERT_FALSE(files.empty());
  for (const auto& f : files) ExpectRoundTrip(LoadScene(f.string()), f.string());
}

constexpr const char* kEverything = R"(name: every-key
description: "quotes \" and backslashes \\ survive; so does §"
duration: 12.5
dt: 0.002
control_period: 0.02
stop_on_collision: true
plant: dynamic
seed: 42
robot: {wheelbase: 0.6, track: 0.45, wheel_radius: 0.09, wheel_width: 0.06, mass: 25,
        max_steer: 0.5, max_speed: 2.5, max_accel: 4, max_steer_rate: 3, saturate_inputs: true,
        body: {length: 0.8, width: 0.5, height: 0.25, rear_overhang: 0.15}}
dynamics: {gravity: 9, wheel_mass: 0.7, ground_friction: 0.8, wheel_friction: 0.9, drive: all,
           max_wheel_torque: 3.5, speed_gain: 4, steer_rate: 6, steer_torque: 15, solver_iterations: 20}
start: {x: -3, y: 3, theta: 0.2, v: 0.1, phi: -0.4}
goal: {x: 3, y: 1, tolerance: 0.05}
obstacles:
  - {name: b, shape: {type: box, size: [0.4, 0.6, 0.8], yaw: 0.3}, motion: {type: fixed, start: [4.5, 5]}, mass: 2}
  - {shape: {type: sphere, radius: 0.3}, motion: {type: constant_velocity, start: [0, 2], velocity: [-0.2, -0.2]}}
  - motion: {type: constant_acceleration, start: [-1, 1], velocity: [0.1, 0.1], acceleration: [0.3, -0.2]}
  - motion: {type: circular, start: [-3, 2], centre: [-3, 1], angular_rate: 2, angular_acceleration: 0.1}
  - motion: {type: waypoints, start: [0, 0], waypoints: [[1, 0], [1, 1]], speed: 0.5, loop: true}
  - motion: {type: waypoints_timed, waypoints: [[0.1, 2, 2], [1.5, 2.5, 2]]}
controller: {type: sdre, cost: mohammadi2016, apf: {w: 0.1, r_ob: 0.3}, alpha: [0.2, 0.8, 0.4],
             epsilon: 0.002, v_floor: 0.02, Q: [40, 41, 2, 3, 20], R: [10, 6],
             riccati: {residual_tolerance: 1e-8, stability_margin: 1e-7, max_newton_iterations: 20,
                       max_sign_iterations: 80}}
sensing:
  obstacles: {position_std: 0.1, velocity_std: 0.2, position_bias: [0.01, -0.02], velocity_bias: [0, 0.1],
              range: 4, field_of_view: 3, dropout: 0.25, on_dropout: extrapolate, latency: 0.04, period: 0.06}
  state: {noise_std: [0.01, 0.02, 0.003, 0.04, 0.005], latency: 0.02}
  actuation: {input_delay: 0.04, disturbance: {accel: 0.1, accel_std: 0.2, yaw_rate: -0.01, yaw_rate_std: 0.02}}
output: {trajectory: false, plots: false,
         render: {enabled: true, width: 320, height: 240, fps: 12.5, frames: every, every: 3, video: false,
                  camera: perspective, overlay: false, eye: [1, 2, 3], target: [0, 0, 0.5]}}
expect: {collision: true, reach_within: 6, min_clearance_above: -0.05, final_error_below: 0.2,
         max_riccati_failures: 3, admissible: false}
)";

TEST(CanonicalScene, EveryKeyRoundTrips) {
  const Scene s = LoadSceneFromString(kEverything, "every.yaml");
  ExpectRoundTrip(s, "every key");
  const std::string text = CanonicalSceneYaml(s);
  for (const char* expected : {"description: \"quotes \\\" and backslashes \\\\ survive; so does §\"",
                               "  - name: \"obstacle2\"", "      waypoints: [[0.1, 2, 2], [1.5, 2.5, 2]]",
                               "    eye: [1, 2, 3]", "  max_riccati_failures: 3", "  fps: 12.5"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << "\nin\n" << text;
  }
  // A different value anywhere but the output block is a different hash, and a
  // different canonical text everywhere.
  for (const char* change : {"dt=0.001", "obstacles[4].motion.loop=false", "controller.apf.w=0.2",
                             "expect.admissible=true", "seed=43", "sensing.obstacles.on_dropout=hold",
                             "sensing.actuation.disturbance.yaw_rate=0", "plant=kinematic"}) {
    EXPECT_NE(SceneHash(LoadSceneFromString(kEverything, "every.yaml", {config::Set(change)})), SceneHash(s))
        << change;
  }
}

// scene_hash identifies the experiment: what a run writes (the output block) is not part
// of it, and the hash is of the canonical text with exactly that block left out.
TEST(CanonicalScene, SceneHashLeavesOutTheOutputBlockAndNothingElse) {
  const Scene s = LoadSceneFromString(kEverything, "every.yaml");
  const std::string all = CanonicalSceneYaml(s);
  const std::string experiment = ExperimentYaml(s);
  EXPECT_EQ(SceneHash(s), Fnv1a64Hex(experiment));
  const size_t from = all.find("\noutput:\n");
  ASSERT_NE(from, std::string::npos) << all;
  const size_t to = all.find("\nexpect:", from + 1);
  ASSERT_NE(to, std::string::npos) << all;
  EXPECT_EQ(experiment, all.substr(0, from) + all.substr(to)) << "the output block is " << all.substr(from, to - from);
  for (const char* change : {"output.render.eye=[1, 2, 4]", "output.render.enabled=false", "output.plots=true",
                             "output.plots={width: 900, height: 500, formats: [png]}", "output.trajectory=true"}) {
    const Scene changed = LoadSceneFromString(kEverything, "every.yaml", {config::Set(change)});
    EXPECT_NE(CanonicalSceneYaml(changed), all) << change;
    EXPECT_EQ(SceneHash(changed), SceneHash(s)) << change;
  }
}

// seed and sensing came later: at their defaults they are left out, so that older scenes
// keep their canonical text and hash; anything else is written whole.
TEST(CanonicalScene, SeedAndSensingAreLeftOutAtTheirDefaults) {
  const std::string base = "name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n";
  const Scene plain = LoadSceneFromString(base, "a.yaml");
  const Scene spelled = LoadSceneFromString(
      base + "seed: 0\nsensing: {obstacles: {dropout: 0, on_dropout: hold}, state: {latency: 0}}\n", "b.yaml");
  EXPECT_EQ(CanonicalSceneYaml(spelled), CanonicalSceneYaml(plain));
  EXPECT_EQ(CanonicalSceneYaml(plain).find("seed"), std::string::npos);
  EXPECT_EQ(CanonicalSceneYaml(plain).find("sensing"), std::string::npos);
  const std::string noisy =
      CanonicalSceneYaml(LoadSceneFromString(base + "seed: 3\nsensing: {state: {latency: 0.01}}\n", "c.yaml"));
  for (const char* line : {"seed: 3\n", "sensing:\n", "    position_std: 0\n", "    latency: 0.01\n"}) {
    EXPECT_NE(noisy.find(line), std::string::npos) << line << "\nin\n" << noisy;
  }
}

TEST(CanonicalScene, SpellsOutEveryDefault) {
  const std::string text = CanonicalSceneYaml(LoadSceneFromString(
      "name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\n", "min.yaml"));
  for (const char* line : {"duration: 10\n", "  wheelbase: 0.5\n", "  cost: ppf\n", "    w: 1\n",
                           "  Q: [50, 50, 1, 1, 30]\n", "    residual_tolerance: 1e-09\n", "obstacles: []\n",
                           "expect: {}\n"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\nin\n" << text;
  }
  // Keys the chosen variants do not use are not written (the text must load again).
  EXPECT_EQ(text.find("working_point"), std::string::npos);
  EXPECT_EQ(text.find("eye"), std::string::npos);
}

}  // namespace
}  // namespace testbed::scene
