#include "sweep/sweep_loader.h"

#include <gtest/gtest.h>

#include "config/scene_error.h"
#include "scene/canonical_scene.h"
#include "scene/scene_loader.h"
#include "tests/sweep/sweep_test_files.h"

namespace testbed::sweep {
namespace {

using testing::WriteSweep;

std::filesystem::path Dir(const std::string& name) { return testing_files::FreshDir("sweep_loader", name, true); }

SweepDefinition Load(const std::string& name, const std::string& text) {
  return LoadSweep(WriteSweep(Dir(name), text).string());
}

// The error's text after the sweep file's path.
std::string LoadError(const std::string& name, const std::string& text) {
  const std::filesystem::path file = WriteSweep(Dir(name), text);
  try {
    LoadSweep(file.string());
  } catch (const config::SceneError& e) {
    const std::string what = e.what();
    return what.rfind(file.string(), 0) == 0 ? what.substr(file.string().size()) : what;
  }
  return "";
}

const std::string kMethods =
    "methods:\n  lqr: {controller: {type: lqr, Q: [50, 50, 1, 1, 30], R: [5, 5]}}\n  ppf: {controller.cost: ppf}\n";

TEST(SweepLoader, GridsFormTheirProductInRunOrder) {
  const SweepDefinition s = Load("product", kMethods +
                                                "grid:\n  goal.tolerance: [1, 2, 3]\n"
                                                "  obstacles[0].shape.radius: {linspace: [0.1, 0.3, 2]}\n");
  EXPECT_EQ(s.RunCount(), 12);
  EXPECT_EQ(s.columns, (std::vector<std::string>{"method", "goal.tolerance", "obstacles[0].shape.radius"}));
  const RunCoordinates at = CoordinatesOf(s, 7);  // ((1·2 + 1)·1 + 0)·2 + 1
  EXPECT_EQ(at.method, 1u);
  EXPECT_EQ(at.grid_index, (std::vector<size_t>{1, 1}));
  const MaterializedRun run = Materialize(s, 7);
  EXPECT_EQ(run.cells, (std::vector<std::string>{"ppf", "2", "0.3"}));
  EXPECT_EQ(run.scene->obstacles[0].shape.radius, 0.3);
  EXPECT_EQ(run.scene->goal.tolerance, 2.0);
  EXPECT_EQ(run.scene->name, "t-7");
}

TEST(SweepLoader, LogspaceAndLinspaceHitTheirEndPointsExactly) {
  const SweepDefinition s = Load("spaced", "grid:\n  controller.apf.w: {logspace: [0.01, 100, 5]}\n"
                                           "  controller.apf.s: {linspace: [0.1, 0.7, 4]}\n");
  EXPECT_EQ(s.grid[0].texts, (std::vector<std::string>{"0.01", "0.1", "1", "10", "100"}));
  EXPECT_EQ(s.grid[1].texts.front(), "0.1");
  EXPECT_EQ(s.grid[1].texts.back(), "0.7");
}

TEST(SweepLoader, AnInvalidGridPointNamesItsIndexAndPlace) {
  const std::string file = (Dir("alpha") / "sweep.yaml").string();
  // Both the sweep's message and the scene's are placed at the bad value, line 4 column 39.
  EXPECT_EQ(LoadError("alpha", "grid:\n  controller.alpha: [[0.3, 0.7, 0.5], [0.5, 0.5, 0.5]]\n"),
            ":4:39: grid.controller.alpha: run 1 (method base, grid point 1: controller.alpha=[0.5, 0.5, 0.5]) "
            "is not a valid scene: " + file + ":4:39: controller.alpha: alpha1 = alpha2 = 0.5 makes the SDC pair "
            "(A, B) uncontrollable; choose alpha1 != alpha2");
}

TEST(SweepLoader, AKeyAMethodDoesNotUseIsAnError) {
  // LQR has no potential field: a grid over its weight cannot apply to the lqr method.
  EXPECT_NE(LoadError("lqr_apf", kMethods + "grid:\n  controller.apf.w: [1, 2]\n")
                .find("grid.controller.apf.w: run 0 (method lqr, grid point 0: controller.apf.w=1) is not a valid "
                      "scene"),
            std::string::npos);
}

TEST(SweepLoader, KeysTheSceneLacksAreErrorsAtTheKey) {
  EXPECT_EQ(LoadError("nokey", "grid:\n  controller.apf.x: [1]\n"),
            ":4:3: grid.controller.apf.x: the scene format has no key 'controller.apf.x'");
  EXPECT_EQ(LoadError("top", "sampels: 3\n"),
            ":3:1: sampels: unknown key 'sampels' (did you mean 'samples'?) (a sweep has name, description, scene, "
            "seed, samples, keep, set, methods, groups, grid, random, reject)");
  EXPECT_NE(LoadError("twice", "grid:\n  goal.x: [1]\ngroups:\n  goal.x: [2]\n").find("'goal.x' overlaps 'goal.x' of groups"),
            std::string::npos);
  EXPECT_EQ(LoadError("inside", "grid:\n  goal.x: [5, 6]\nsamples: 2\nrandom:\n  goal: {x: {uniform: [1, 2]}, y: 0}\n"),
            ":7:3: random.goal: 'goal' overlaps 'goal.x' of grid: a key may be varied once (by grid, groups or "
            "random), and not inside another varied key");
  EXPECT_NE(LoadError("fixed", "samples: 2\nrandom:\n  goal.x: 3\n").find("draws nothing"), std::string::npos);
  EXPECT_EQ(LoadError("keep", "keep: some\n"), ":3:7: keep: unknown keep 'some'; expected one of: failures, all, none");
  EXPECT_EQ(LoadError("seed", "seed: -1\n"), ":3:7: seed: must be an integer >= 0, found -1");
  EXPECT_EQ(LoadError("reject", "samples: 2\nrandom: {goal.x: {uniform: [1, 2]}}\nreject: {min_start_goal_distance: -1}\n"),
            ":5:35: reject.min_start_goal_distance: must be >= 0 m, found -1 m");
  EXPECT_NE(LoadError("scene", "grid:\n  name: [a]\n").find("a sweep names its runs itself"), std::string::npos);
  EXPECT_NE(LoadError("scene", "grid:\n  seed: [1, 2]\n").find("a sweep seeds its runs itself"), std::string::npos);
}

TEST(SweepLoader, NamesFollowTheScenesRuleAndLeaveRoomForTheRunIndex) {
  EXPECT_EQ(LoadError("method_name", "methods:\n  a b: {}\n"),
            ":4:3: methods.a b: name 'a b' must be non-empty and use only letters, digits, '_', '.' and '-' (it "
            "becomes part of output file and column names)");
  const std::filesystem::path dir = Dir("long_name");
  std::ofstream(dir / "sweep.yaml") << "name: " << std::string(65, 'a') << "\nscene: " << testing::kBaseScene << "\n";
  try {
    LoadSweep((dir / "sweep.yaml").string());
    FAIL();
  } catch (const config::SceneError& e) {
    EXPECT_EQ(e.message(), "name is 65 bytes long; at most 64 (its runs are named <name>-<index>)");
  }
}

TEST(SweepLoader, AMissingBaseSceneIsAnErrorAtTheSceneKey) {
  const std::filesystem::path dir = Dir("missing");
  std::ofstream(dir / "sweep.yaml") << "name: m\nscene: nowhere.yaml\n";
  try {
    LoadSweep((dir / "sweep.yaml").string());
    FAIL();
  } catch (const config::SceneError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "scene");
    EXPECT_NE(std::string(e.what()).find("cannot read the base scene"), std::string::npos);
  }
}

TEST(SweepLoader, RunIIsAPureFunctionOfTheFileAndI) {
  const std::string text = kMethods + "seed: 11\nsamples: 20\nrandom:\n  goal.x: {uniform: [2, 4]}\n"
                                      "  goal.y: {normal: {mean: 1, std: 0.5}}\n";
  const SweepDefinition a = Load("pure_a", text), b = Load("pure_b", text);
  const std::string late = ExportRun(a, 17);
  for (std::int64_t i = 0; i < 17; ++i) ExportRun(a, i);  // other runs in between change nothing
  EXPECT_EQ(ExportRun(a, 17).substr(late.find('\n')), late.substr(late.find('\n')));
  EXPECT_EQ(Materialize(b, 17).cells, Materialize(a, 17).cells);
  // Methods of one sample see the same draw; another sample another.
  EXPECT_EQ(Materialize(a, 16).cells[2], Materialize(a, 17).cells[2]);
  EXPECT_NE(Materialize(a, 15).cells[2], Materialize(a, 17).cells[2]);
  // Another seed, other draws.
  const SweepDefinition c = Load("pure_c", kMethods + "seed: 12\nsamples: 20\nrandom:\n  goal.x: {uniform: [2, 4]}\n"
                                                      "  goal.y: {normal: {mean: 1, std: 0.5}}\n");
  EXPECT_NE(Materialize(c, 17).cells[3], Materialize(a, 17).cells[3]);
}

// With a sensing block each run's seed comes from (sweep seed, sample): the methods and
// grid points of one sample share it, samples differ, and the export writes it. Without
// one the seed stays unset, so such sweeps' scenes are as before.
TEST(SweepLoader, RunsWithSensingAreSeededPerSample) {
  const std::string sensing = "set:\n  sensing.obstacles.position_std: 0.1\n";
  const SweepDefinition s = Load("seeded", kMethods + sensing + "seed: 5\nsamples: 3\ngrid:\n  goal.tolerance: [1, 2]\n");
  const long seed = Materialize(s, 0).scene->seed;
  EXPECT_EQ(seed, RunSeed(5, 0));
  EXPECT_GT(seed, 0);
  EXPECT_EQ(Materialize(s, 1).scene->seed, seed);  // the other method
  EXPECT_EQ(Materialize(s, 6).scene->seed, seed);  // the other grid point, sample 0
  EXPECT_NE(Materialize(s, 2).scene->seed, seed);  // sample 1
  EXPECT_NE(ExportRun(s, 2).find("\nseed: " + std::to_string(RunSeed(5, 1)) + "\n"), std::string::npos);
  EXPECT_NE(RunSeed(6, 0), seed);
  const SweepDefinition plain = Load("unseeded", kMethods + "seed: 5\nsamples: 3\n");
  EXPECT_EQ(Materialize(plain, 2).scene->seed, 0);
  EXPECT_EQ(ExportRun(plain, 2).find("\nseed:"), std::string::npos);
}

TEST(SweepLoader, TheExportedSceneLoadsBackToTheSameScene) {
  const SweepDefinition s = Load("export", "samples: 3\nrandom:\n  obstacles[0].motion.velocity: "
                                           "[{uniform: [-0.3, 0]}, {uniform: [-0.3, 0]}]\n");
  const MaterializedRun run = Materialize(s, 2);
  const std::string text = ExportRun(s, 2);
  const scene::Scene back = scene::LoadSceneFromString(text, "exported.yaml");
  EXPECT_EQ(scene::SceneHash(back), scene::SceneHash(run.scene));
  EXPECT_EQ(back.obstacles[0].motion.index(), run.scene->obstacles[0].motion.index());
}

TEST(SweepLoader, RejectedDrawsAreRedrawnUntilTheRulesHold) {
  const SweepDefinition s = Load("reject", "samples: 40\nrandom:\n"
                                           "  obstacles[0].motion.start: [{uniform: [-4, 4]}, {uniform: [0, 6]}]\n"
                                           "reject:\n  obstacle_start_clearance: 1.5\n  min_start_goal_distance: 1\n");
  int redrawn = 0;
  for (std::int64_t i = 0; i < s.RunCount(); ++i) {
    const MaterializedRun run = Materialize(s, i);
    redrawn += run.attempts > 1;
    const Eigen::Vector2d o = std::get<scene::ConstantVelocityMotion>(run.scene->obstacles[0].motion).start;
    // The body lies within 0.7 m of the rear axle: a clearance ≥ 1.5 m keeps centres > 1.5 m apart.
    EXPECT_GT((o - run.scene->start.head<2>()).norm(), 1.5) << i;
  }
  EXPECT_GT(redrawn, 0);  // the rule did reject some draws
  EXPECT_NE(LoadError("never", "samples: 2\nrandom:\n  goal.x: {uniform: [-3, -3]}\n"
                               "  goal.y: {uniform: [3, 3]}\nreject:\n  min_start_goal_distance: 1\n")
                .find("the rejection rules refused 1000 draws of run 0"),
            std::string::npos);
}

}  // namespace
}  // namespace testbed::sweep

namespace testbed::sweep {
namespace {

TEST(SweepLoader, EveryRepositorySweepLoads) {
  const std::vector<std::filesystem::path> files = testing_files::RepositoryYaml(TESTBED_SOURCE_DIR, true);
  ASSERT_GE(files.size(), 7u);
  for (const auto& file : files) {
    try {
      const SweepDefinition s = LoadSweep(file.string());
      EXPECT_GT(s.RunCount(), 0) << file;
    } catch (const config::SceneError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

}  // namespace
}  // namespace testbed::sweep

// Item 10 of the reliability issue: loading checks per axis, so it costs the same for any
// run count (these took 38 h and 59 s when every run was built at load), and a run that is
// invalid only in a combination the axes do not show is its error row, or found by
// CheckEveryRun.
namespace testbed::sweep {
namespace {

TEST(SweepLoader, LoadingDoesNotGrowWithTheRunCount) {
  const SweepDefinition sampled = Load("huge_samples", "samples: 2147483648\nrandom:\n  goal.x: {uniform: [2, 4]}\n");
  EXPECT_EQ(sampled.RunCount(), std::int64_t{1} << 31);
  const SweepDefinition grid = Load("huge_grid", "grid:\n  goal.x: {linspace: [2, 4, 1000]}\n"
                                                 "  goal.y: {linspace: [0, 1, 2000]}\n");
  EXPECT_EQ(grid.RunCount(), 2000000);
}

TEST(SweepLoader, AnInvalidCombinationIsFoundWhenItsRunIsBuilt) {
  // Each value is valid with the others at the base point; 3 ms is no whole number of 2 ms steps.
  const std::string text = "grid:\n  dt: [0.001, 0.002]\n  control_period: [0.01, 0.003]\n";
  const SweepDefinition s = Load("combination", text);
  for (const std::int64_t run : {0, 1, 2}) EXPECT_NO_THROW(Materialize(s, run)) << run;
  try {
    Materialize(s, 3);
    FAIL() << "run 3 is invalid";
  } catch (const config::SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("run 3 (method base, grid point 3: dt=0.002 control_period=0.003) is not a valid scene"),
              std::string::npos) << what;
  }
  try {
    CheckEveryRun(s);
    FAIL() << "CheckEveryRun passed an invalid run";
  } catch (const config::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("run 3 ("), std::string::npos) << e.what();
  }
  std::int64_t seen = 0;
  EXPECT_NO_THROW(CheckEveryRun(Load("every", "grid:\n  goal.x: [2, 3, 4]\n"),
                                [&seen](std::int64_t done, std::int64_t) { seen = done; }));
  EXPECT_EQ(seen, 3);
}

TEST(SweepLoader, EveryDistributionIsCheckedAtTheEndsOfItsSupport) {
  // Sample 0's draw (seed 2) is a valid dropout; the support's high end is not.
  EXPECT_NE(LoadError("support", "seed: 2\nsamples: 2\nrandom:\n  sensing.obstacles.dropout: {uniform: [0, 1.5]}\n")
                .find("random.sensing.obstacles.dropout.uniform: run 0 (method base, sample 0) with this distribution "
                      "at the high end of its support (1.5) is not a valid scene"),
            std::string::npos);
  // A support that the rejection rules would keep from being drawn is still the support.
  EXPECT_NO_THROW(Load("support_ok", "samples: 2\nrandom:\n  sensing.obstacles.dropout: {uniform: [0, 1]}\n"));
}

}  // namespace
}  // namespace testbed::sweep
