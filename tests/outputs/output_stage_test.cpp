// The output stage: what a request names is written (and nothing else), the same run
// gives the same bytes, comparison.json for two plants, the hooks in their order.
#include "outputs/output_stage.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "outputs/metrics_json.h"
#include "outputs/trajectory_csv.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"
#include "tests/test_files.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;
using testing_files::Slurp;

scene::Scene ShortScene() {
  scene::Scene scene;
  scene.name = "stage";
  scene.duration = 1.0;
  scene.goal.position = {2, 0};
  scene::ObstacleConfig ob;
  ob.name = "ob";
  ob.motion = scene::FixedMotion{{1, 1}};
  scene.obstacles.push_back(ob);
  return scene;
}

TEST(OutputStage, WritesEachRunsFilesAsItsSceneSays) {
  const fs::path dir = testing_files::FreshDir("stage", "files", true);
  scene::Scene with = ShortScene(), without = ShortScene();
  without.output.trajectory = false;
  const engine::RunResult a = engine::RunScene(with), b = engine::RunScene(without);
  const OutputReport report = WriteOutputs({{{dir / "a", &with, &a, "a"}, {dir / "b", &without, &b, "b"}}});
  EXPECT_EQ(report.files, (std::vector<fs::path>{dir / "a" / "scene.yaml", dir / "a" / "trajectory.csv",
                                                 dir / "a" / "metrics.json", dir / "b" / "scene.yaml",
                                                 dir / "b" / "metrics.json"}));
  EXPECT_FALSE(fs::exists(dir / "b" / "trajectory.csv"));
  EXPECT_FALSE(report.plots);
  EXPECT_FALSE(report.comparison.has_value());
  EXPECT_EQ(Slurp(dir / "a" / "metrics.json"), MetricsJson(with, a.metrics).dump(2) + "\n");
  EXPECT_EQ(Slurp(dir / "a" / "trajectory.csv"), TrajectoryCsv(with, a));
  // The effective scene: it loads back to the scene that ran.
  const scene::Scene again = scene::LoadScene((dir / "b" / "scene.yaml").string());
  EXPECT_EQ(scene::CanonicalSceneYaml(again), scene::CanonicalSceneYaml(without));
  EXPECT_FALSE(again.output.trajectory);
  fs::remove_all(dir);
}

// A run stopped by a contact at t = 0 has no control step: its files are written, and no
// plots (there is no trajectory to draw), rather than a failure of the plots.
TEST(OutputStage, ARunWithoutControlStepsHasItsFilesButNoPlots) {
  const fs::path dir = testing_files::FreshDir("stage", "no-steps", true);
  scene::Scene scene = ShortScene();
  scene.obstacles[0].motion = scene::FixedMotion{{0.2, 0}};  // under the robot at the start
  scene.stop_on_collision = true;
  const engine::RunResult r = engine::RunScene(scene);
  ASSERT_TRUE(r.trajectory.empty());
  ASSERT_TRUE(scene.output.plots.enabled);
  OutputRequest request;
  request.runs.push_back({dir / "run", &scene, &r, "kinematic"});
  request.plots_dir = dir / "run" / "plots";
  const OutputReport report = WriteOutputs(request);
  EXPECT_FALSE(report.plots);
  EXPECT_FALSE(fs::exists(dir / "run" / "plots"));
  EXPECT_EQ(Slurp(dir / "run" / "metrics.json"), MetricsJson(scene, r.metrics).dump(2) + "\n");
  fs::remove_all(dir);
}

TEST(OutputStage, SameRunSameBytes) {
  const fs::path dir = testing_files::FreshDir("stage", "bytes", true);
  const scene::Scene scene = ShortScene();
  const engine::RunResult a = engine::RunScene(scene), b = engine::RunScene(scene);
  WriteOutputs({{{dir / "a", &scene, &a, ""}}});
  WriteOutputs({{{dir / "b", &scene, &b, ""}}});
  for (const char* f : {"metrics.json", "trajectory.csv"}) EXPECT_EQ(Slurp(dir / "a" / f), Slurp(dir / "b" / f)) << f;
  fs::remove_all(dir);
}

TEST(OutputStage, ComparisonAndHooksInOrder) {
  const fs::path dir = testing_files::FreshDir("stage", "compare", true);
  scene::Scene kin = ShortScene(), dyn = ShortScene();
  dyn.plant = scene::PlantType::kDynamic;
  const engine::RunResult k = engine::RunScene(kin), d = engine::RunScene(dyn);
  std::vector<std::string> calls;
  OutputRequest request;
  request.runs = {{dir / "kinematic", &kin, &k, "kinematic"}, {dir / "dynamic", &dyn, &d, "dynamic"}};
  request.comparison_file = dir / "comparison.json";
  request.comparison_scene = &kin;
  request.written = [&](const OutputReport& r) {
    calls.push_back("written");
    EXPECT_TRUE(r.comparison.has_value());
    EXPECT_TRUE(fs::exists(dir / "comparison.json"));
  };
  request.render = [&](const RunArtefacts& run) {
    calls.push_back("render " + run.label);
    return run.label + "\n";
  };
  const OutputReport report = WriteOutputs(request);
  EXPECT_EQ(calls, (std::vector<std::string>{"written", "render kinematic", "render dynamic"}));
  EXPECT_EQ(report.rendered, "kinematic\ndynamic\n");
  EXPECT_EQ(Slurp(dir / "comparison.json"), ComparisonJson(kin, *report.comparison).dump(2) + "\n");
  request.runs.pop_back();
  EXPECT_THROW(WriteOutputs(request), std::invalid_argument);  // a comparison needs two runs
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::outputs
