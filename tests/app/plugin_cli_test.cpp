// A plug-in through the command line: run, check, compare and sweeps load it before
// anything runs, bad ones are exit 2 at the key's FILE:LINE:COL with nothing written, a
// compute error fails the run (exit 1) or is a sweep's error row, export neither loads it
// nor forgets which bytes it was, and the example plug-in gives the in-tree law's numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/test_files.h"

namespace {

namespace fs = std::filesystem;

using Result = testbed::testing_files::CommandResult;
using testbed::testing_files::Capture;
using testbed::testing_files::Slurp;

Result RunCli(const std::string& args) { return Capture(std::string(TESTBED_CLI) + " " + args); }

fs::path TempDir(const std::string& name) { return testbed::testing_files::FreshDir("plugin-cli", name, true); }

// A short crossing (an obstacle across the way) with this controller block (flow YAML).
std::string Scene(const std::string& controller) {
  return "name: plugin-scene\nduration: 2\nstart: {x: 0, y: 0, theta: 0, v: 0, phi: 0}\ngoal: {x: 6, y: 0}\n"
         "obstacles:\n  - name: crossing\n    motion: {type: constant_velocity, start: [3, -1.5], velocity: [0, 0.5]}\n"
         "controller: " + controller + "\n";
}

fs::path Write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string Plugin(const std::string& library, const std::string& params = "{}") {
  return "{type: plugin, library: " + library + ", params: " + params + "}";
}

TEST(PluginCli, ABadPluginIsExitTwoAtItsKeyBeforeAnythingRuns) {
  const fs::path dir = TempDir("bad");
  const fs::path scene = Write(dir, "s.yaml", Scene(Plugin(TESTBED_TEST_PLUGIN_ABI2)));
  for (const std::string command : {"run", "check", "compare"}) {
    const fs::path out = dir / ("out-" + command);
    const Result r = RunCli(command + " " + scene.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << command << ": " << r.out;
    EXPECT_NE(r.out.find(scene.string() + ":8:37: controller.library: built for plug-in ABI 2.0"), std::string::npos)
        << command << ": " << r.out;
    EXPECT_FALSE(fs::exists(out)) << command;
  }
  const fs::path rejecting = Write(dir, "r.yaml", Scene(Plugin(TESTBED_TEST_PLUGIN_OK, "{reject: 1}")));
  const Result r = RunCli("run " + rejecting.string() + " --out " + (dir / "r").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("controller.params: the plug-in refused them: params rejected: {\"reject\":1}"), std::string::npos)
      << r.out;
}

TEST(PluginCli, ARelativeLibraryIsTheScenesAndExportWritesItAbsoluteWithItsHash) {
  const fs::path dir = TempDir("relative");
  fs::copy_file(TESTBED_TEST_PLUGIN_NOENTRY, dir / "lib.so");  // export must not load it
  const fs::path scene = Write(dir, "s.yaml", Scene(Plugin("lib.so")));
  const Result exported = RunCli("export " + scene.string());
  ASSERT_EQ(exported.code, 0) << exported.out;
  EXPECT_NE(exported.out.find("library: \"" + (dir / "lib.so").string() + "\""), std::string::npos) << exported.out;
  EXPECT_NE(exported.out.find("library_sha256: \""), std::string::npos) << exported.out;
  const fs::path again = Write(dir, "exported.yaml", exported.out);
  const auto body = [](const std::string& s) { return s.substr(s.find('\n')); };  // past the comment naming the file
  EXPECT_EQ(body(RunCli("export " + again.string()).out), body(exported.out));  // the pinned hash holds
  fs::copy_file(TESTBED_TEST_PLUGIN_OK, dir / "lib.so", fs::copy_options::overwrite_existing);
  const Result changed = RunCli("export " + again.string());
  EXPECT_EQ(changed.code, 2) << changed.out;
  EXPECT_NE(changed.out.find("controller.library_sha256: '" + (dir / "lib.so").string() +
                             "' has changed since the scene was written"),
            std::string::npos)
      << changed.out;
}

TEST(PluginCli, AComputeErrorFailsTheRunAndIsASweepsErrorRow) {
  const fs::path dir = TempDir("compute");
  const fs::path scene = Write(dir, "s.yaml", Scene(Plugin(TESTBED_TEST_PLUGIN_OK, "{fail: true}")));
  const Result r = RunCli("run -q " + scene.string() + " --out " + (dir / "run").string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("failed at t = 0.5 s: deliberate failure at 0.50 s"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "run"));

  const fs::path sweep = Write(dir, "sweep.yaml",
                               "name: plugin-sweep\nscene: s.yaml\nmethods:\n"
                               "  failing: {}\n"
                               "  fine: {controller.params: {fine: true}}\n");
  const Result s = RunCli("sweep run -q " + sweep.string() + " --out " + (dir / "sweep").string());
  EXPECT_EQ(s.code, 0) << s.out;
  const std::string results = Slurp(dir / "sweep" / "results.csv");
  EXPECT_NE(results.find("0,failing,"), std::string::npos) << results;
  EXPECT_NE(results.find(",error,plug-in test ("), std::string::npos) << results;
  EXPECT_NE(results.find("deliberate failure at 0.50 s"), std::string::npos) << results;
  EXPECT_NE(results.find("plugin.calls"), std::string::npos) << results;  // the law's run value, a column
}

TEST(PluginCli, ASweepMethodsBadPluginIsExitTwoBeforeAnyRunStarts) {
  const fs::path dir = TempDir("sweep-bad");
  Write(dir, "s.yaml", Scene("{type: sdre}"));
  const fs::path sweep = Write(dir, "sweep.yaml",
                               "name: plugin-sweep\nscene: s.yaml\nmethods:\n"
                               "  ppf: {}\n"
                               "  mine: {controller: " + Plugin(TESTBED_TEST_PLUGIN_OK, "{reject: true}") + "}\n");
  for (const std::string& command : std::vector<std::string>{"sweep check", "sweep run -q --out " + (dir / "out").string()}) {
    const Result r = RunCli(command + " " + sweep.string());
    EXPECT_EQ(r.code, 2) << command << ": " << r.out;
    EXPECT_NE(r.out.find(sweep.string() + ":5:"), std::string::npos) << command << ": " << r.out;
    EXPECT_NE(r.out.find("params rejected"), std::string::npos) << command << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir / "out")) << command;
  }
}

// compare runs one law on both plants: the plug-in's columns and values in both runs.
TEST(PluginCli, CompareRunsThePluginOnBothPlants) {
  const fs::path dir = TempDir("compare");
  const fs::path scene = Write(dir, "s.yaml", Scene(Plugin(TESTBED_TEST_PLUGIN_OK)));
  const Result r = RunCli("compare -q --no-plots " + scene.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* plant : {"kinematic", "dynamic"}) {
    EXPECT_NE(Slurp(dir / "out" / plant / "metrics.json").find("\"plugin.calls\": 200"), std::string::npos) << plant;
  }
}

// results.csv's law columns are the union over the laws loading builds: a grid value
// that makes another law adds its run values, empty in the other runs' rows.
TEST(PluginCli, TheLawColumnsAreTheUnionOverTheLawsLoadingBuilds) {
  const fs::path dir = TempDir("union");
  Write(dir, "s.yaml", Scene("{type: pure_pursuit}"));
  const fs::path sweep = Write(dir, "sweep.yaml", "name: union\nscene: s.yaml\ngrid:\n  controller.type: [pure_pursuit, sdre]\n");
  const Result r = RunCli("sweep run -q --no-plots " + sweep.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string results = Slurp(dir / "out" / "results.csv");
  EXPECT_NE(results.find(",inadmissible_control_steps,braking_steps,riccati_failures,control_steps,"), std::string::npos)
      << results;
  const std::string summary = Slurp(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"riccati_failure_rate\": 0.0"), std::string::npos) << summary;  // over the sdre run
}

// A plug-in is a nominal law like any other: the CBF filter wraps it, the sensing model
// shapes what it sees, and both write their columns and metrics beside its own.
TEST(PluginCli, TheSafetyFilterWrapsAPluginAndSensingShapesItsObservation) {
  const fs::path dir = TempDir("stack");
  const std::string controller = "{type: plugin, library: " + std::string(TESTBED_TEST_PLUGIN_OK) +
                                 ", safety_filter: {type: cbf}}\nseed: 3\nsensing:\n  obstacles: {position_std: 0.05}\n"
                                 "  actuation: {input_delay: 0.02}";
  const fs::path scene = Write(dir, "s.yaml", Scene(controller));
  const Result r = RunCli("run -q --no-plots " + scene.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string csv = Slurp(dir / "out" / "trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* column : {",plugin.time,", ",plugin.first_x,", ",a_nom,omega_nom,cbf_rows,", ",x_meas,",
                             ",obstacle.crossing.x_meas,"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column << " in " << header;
  }
  const std::string metrics = Slurp(dir / "out" / "metrics.json");
  EXPECT_NE(metrics.find("\"safety_filter\": {\n    \"type\": \"cbf\""), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"sensing\": {"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"plugin.calls\": 200"), std::string::npos) << metrics;  // 2 s at 10 ms
}

// The example plug-in and the in-tree law: the same numbers in every trajectory column and
// every metric, only the law's column names differ ("plugin.ttc" and "ttc").
TEST(PluginCli, TheExamplePluginGivesTheInTreeLawsNumbers) {
  const fs::path dir = TempDir("example");
  const fs::path plugin = Write(dir, "plugin.yaml", Scene(Plugin(TESTBED_EXAMPLE_PLUGIN)));
  const fs::path tree = Write(dir, "tree.yaml", Scene("{type: pure_pursuit}"));
  ASSERT_EQ(RunCli("run -q --no-plots " + plugin.string() + " --out " + (dir / "p").string()).code, 0);
  ASSERT_EQ(RunCli("run -q --no-plots " + tree.string() + " --out " + (dir / "t").string()).code, 0);
  std::string p = Slurp(dir / "p" / "trajectory.csv"), t = Slurp(dir / "t" / "trajectory.csv");
  const std::string p_header = p.substr(0, p.find('\n')), t_header = t.substr(0, t.find('\n'));
  EXPECT_NE(p_header.find(",plugin.ttc,plugin.braking"), std::string::npos) << p_header;
  EXPECT_NE(t_header.find(",ttc,braking"), std::string::npos) << t_header;
  // braking is a flag in-tree ("0"/"1") and a number from the plug-in ("0"/"1" too).
  EXPECT_EQ(p.substr(p.find('\n')), t.substr(t.find('\n')));
  const std::string pm = Slurp(dir / "p" / "metrics.json"), tm = Slurp(dir / "t" / "metrics.json");
  EXPECT_NE(pm.find("\"plugin.braking_steps\": "), std::string::npos) << pm;
  EXPECT_NE(pm.find("\"library_sha256\": \""), std::string::npos) << pm;
  nlohmann::ordered_json a = nlohmann::ordered_json::parse(pm), b = nlohmann::ordered_json::parse(tm);
  EXPECT_EQ(a["controller"], "plugin");
  EXPECT_EQ(b["controller"], "pure_pursuit");
  EXPECT_EQ(a["library"], TESTBED_EXAMPLE_PLUGIN);
  for (const char* key : {"scene_hash", "controller", "library", "library_sha256"}) {
    a.erase(key);
    b.erase(key);
  }
  EXPECT_EQ(a.dump().replace(a.dump().find("plugin.braking_steps"), 7, ""), b.dump());
}

}  // namespace
