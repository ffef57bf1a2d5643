// Every paper scene exists for every method the paper compares there, loads, and runs
// to its end on the kinematic and on the dynamic plant without numerical failure. Outcomes are reported
// (docs/paper.md, metrics.json), not asserted: the paper's parameters are partly unknown.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "engine/simulation.h"
#include "scene/scene_loader.h"

namespace testbed::engine {
namespace {

namespace fs = std::filesystem;
const fs::path kPaperDir = fs::path(TESTBED_SOURCE_DIR) / "scenes" / "paper";

TEST(PaperScenes, EveryScenarioHasEveryComparedMethod) {
  const std::set<std::string> expected = {
      "constant-velocity-ppf", "constant-velocity-lqr",
      "constant-acceleration-ppf", "constant-acceleration-lqr",
      "circular-ppf", "circular-lqr",
      "fixed-near-goal-mohammadi2016", "fixed-near-goal-rostami2018", "fixed-near-goal-ppf",
      "fixed-near-start-mohammadi2016", "fixed-near-start-rostami2018", "fixed-near-start-ppf"};
  std::set<std::string> found;
  for (const auto& entry : fs::directory_iterator(kPaperDir)) {
    found.insert(scene::LoadScene(entry.path().string())->name);
  }
  for (const std::string& name : expected) EXPECT_TRUE(found.count(name)) << name;
}

class PaperScenesOnPlant : public testing::TestWithParam<scene::PlantType> {};

TEST_P(PaperScenesOnPlant, EveryOneRunsToTheEndWithFiniteMetrics) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kPaperDir)) {
    scene::Scene scene = scene::LoadScene(entry.path().string());
    scene.plant = GetParam();
    const RunResult r = RunScene(scene);
    const RunMetrics& m = r.metrics;
    EXPECT_FALSE(m.numerical_failure.has_value()) << scene.name << ": " << *m.numerical_failure;
    EXPECT_NEAR(m.simulated_time, scene.duration, 1e-9) << scene.name;
    EXPECT_TRUE(std::isfinite(m.min_clearance) && std::isfinite(m.path_length) &&
                std::isfinite(m.max_abs_a) && std::isfinite(m.max_abs_omega))
        << scene.name;
    for (const ControlSample& s : r.trajectory) {
      ASSERT_TRUE(s.state.allFinite() && s.commanded.allFinite()) << scene.name << " t=" << s.time;
    }
    ++count;
  }
  EXPECT_GE(count, 12);
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, PaperScenesOnPlant,
                         testing::Values(scene::PlantType::kKinematic, scene::PlantType::kDynamic),
                         [](const testing::TestParamInfo<scene::PlantType>& param_info) {
                           return std::string(ToString(param_info.param));
                         });

}  // namespace
}  // namespace testbed::engine
