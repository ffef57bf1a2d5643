// The `testbed` command line end to end: help, exit codes, error messages naming the
// file, line and key, expectations, and byte-identical outputs for the same scene.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>

#include "tests/test_files.h"

namespace {

namespace fs = std::filesystem;

using Result = testbed::testing_files::CommandResult;
using testbed::testing_files::Capture;

Result RunCli(const std::string& args) { return Capture(std::string(TESTBED_CLI) + " " + args); }

using testbed::testing_files::Slurp;

fs::path TempDir(const std::string& name) { return testbed::testing_files::FreshDir("cli", name, true); }

fs::path WriteScene(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "scene.yaml";
  std::ofstream(p) << text;
  return p;
}

const std::string kScene = std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf.yaml";

TEST(Cli, HelpOnEveryCommand) {
  for (const std::string args : {"--help", "run --help", "check --help", "compare --help", "export --help",
                                 "overlay --help"}) {
    const Result r = RunCli(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
    if (args != "--help" && args != "overlay --help") {  // overlay changes no scene
      EXPECT_NE(r.out.find("--set"), std::string::npos) << args;
    }
  }
  const std::string top = RunCli("--help").out;
  EXPECT_NE(top.find("check"), std::string::npos);
  EXPECT_NE(top.find("3 a bug"), std::string::npos) << top;
}

TEST(Cli, VersionIsTheProjectsVersion) {
  const Result r = RunCli("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out, std::string("testbed ") + TESTBED_VERSION + "\n");
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(RunCli("").code, 2);
  EXPECT_EQ(RunCli("frobnicate").code, 2);
  EXPECT_EQ(RunCli("run /nonexistent/scene.yaml").code, 2);
  EXPECT_EQ(RunCli("run " + kScene + " --plant quantum").code, 2);
}

TEST(Cli, RunWritesOutputsAndSummary) {
  const fs::path out = TempDir("run");
  const Result r = RunCli("run " + kScene + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("scene constant-velocity-ppf"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("min clearance"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(out / "metrics.json.partial"));
  EXPECT_TRUE(fs::exists(out / "plots" / "route.png"));
  EXPECT_TRUE(fs::exists(out / "plots" / "input.svg"));
  EXPECT_NE(r.out.find("plots "), std::string::npos) << r.out;
  const std::string metrics = Slurp(out / "metrics.json");
  EXPECT_NE(metrics.find("\"scene\": \"constant-velocity-ppf\""), std::string::npos);
  EXPECT_NE(metrics.find("\"scene_hash\": \""), std::string::npos);
  EXPECT_NE(metrics.find("\"riccati_failures\""), std::string::npos);
  fs::remove_all(out);
}

TEST(Cli, SameSceneSameBytesOnBothPlants) {
  for (const std::string plant : {"kinematic", "dynamic"}) {
    const fs::path a = TempDir("det_a_" + plant), b = TempDir("det_b_" + plant);
    ASSERT_EQ(RunCli("run -q " + kScene + " --plant " + plant + " --out " + a.string()).code, 0);
    ASSERT_EQ(RunCli("run -q " + kScene + " --plant " + plant + " --out " + b.string()).code, 0);
    // Every file the run wrote, the figures' scripts, data and PDFs included.
    size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(a)) {
      if (!entry.is_regular_file()) continue;
      const fs::path rel = fs::relative(entry.path(), a);
      const std::string x = Slurp(entry.path()), y = Slurp(b / rel);
      EXPECT_TRUE(x == y) << plant << ": " << rel << " differs between two runs of the same scene";
      ++files;
    }
    EXPECT_GE(files, 30u);  // scene, metrics, trajectory, 5 figures x (3 formats + script), data
    for (const char* f : {"scene.yaml", "metrics.json", "trajectory.csv", "plots/route.pdf", "plots/clearance.png"}) {
      EXPECT_FALSE(Slurp(a / f).empty()) << f;
    }
    EXPECT_NE(Slurp(a / "metrics.json").find("\"plant\": \"" + plant + "\""), std::string::npos);
    fs::remove_all(a);
    fs::remove_all(b);
  }
}

// The safety filter's time per step is printed, and nothing timed reaches the files: two
// runs of a filtered scene write the same bytes.
// Item 11 of the reliability issue: the PDFs' fixed creation date once depended on the
// time zone's offset (padded), so bytes differed between zones. Every figure file, every
// zone and locale, the same bytes.
TEST(Cli, PlotsAreTheSameBytesInEveryTimeZoneAndLocale) {
  const std::string scene = std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/head-on-none.yaml";
  const auto plots = [&](const std::string& env, const std::string& name) {
    const fs::path out = TempDir("tz-" + name);
    const Result r = Capture(env + " " + TESTBED_CLI + " run -q " + scene +
                             " --set 'output.plots.formats=[png, svg, pdf]' --out " + out.string());
    EXPECT_EQ(r.code, 0) << env << ": " << r.out;
    return out / "plots";
  };
  const fs::path utc = plots("TZ=UTC", "utc");
  std::vector<std::pair<std::string, std::string>> envs = {{"TZ=Asia/Tokyo", "tokyo"},
                                                           {"TZ=America/New_York", "new-york"}};
  if (Capture("locale -a").out.find("de_DE.utf8") != std::string::npos) {
    envs.emplace_back("TZ=Europe/Berlin LC_ALL=de_DE.UTF-8", "de");
  }
  for (const auto& [env, name] : envs) {
    const fs::path other = plots(env, name);
    size_t files = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(utc)) {
      EXPECT_EQ(Slurp(e.path()), Slurp(other / e.path().filename())) << env << ": " << e.path().filename();
      ++files;
    }
    EXPECT_GT(files, 15u);
  }
}

TEST(Cli, FilterTimeIsPrintedNeverWritten) {
  const std::string scene = std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf-cbf.yaml";
  const fs::path a = TempDir("cbf_a"), b = TempDir("cbf_b");
  const Result r = RunCli("run --no-plots " + scene + " --out " + a.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("  safety filter   barrier active "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  filter time     median "), std::string::npos) << r.out;
  ASSERT_EQ(RunCli("run -q --no-plots " + scene + " --out " + b.string()).code, 0);
  for (const char* f : {"scene.yaml", "metrics.json", "trajectory.csv"}) {
    EXPECT_TRUE(Slurp(a / f) == Slurp(b / f)) << f << " differs between two runs";
  }
  EXPECT_NE(Slurp(a / "metrics.json").find("\"safety_filter\": {"), std::string::npos);
  EXPECT_EQ(Slurp(a / "metrics.json").find("time_us"), std::string::npos);
  fs::remove_all(a);
  fs::remove_all(b);
}

// ffprobe's count of decoded video frames and the size, "W,H,N".
std::string Probe(const fs::path& video) {
  std::string out = Capture("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                            "stream=width,height,nb_read_frames,pix_fmt,codec_name -of csv=p=0 " +
                            video.string()).out;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// A 1 s run at 10 fps has frames at t = 0, 0.1, ..., 1.0: 11 of them.
// A 1 s scene with one fixed obstacle, rendered small as `render` (a YAML map) says.
std::string ShortRenderScene(const std::string& render) {
  return "name: short\nduration: 1\nstart: {x: 0, y: 0}\ngoal: {x: 2, y: 0}\n"
         "obstacles:\n  - motion: {type: fixed, start: [1, 1]}\n"
         "output:\n  plots: false\n  render: " + render + "\n";
}

TEST(Cli, RenderWritesAVideoWithTheExpectedFramesAndSize) {
  const fs::path dir = TempDir("render");
  const fs::path scene = WriteScene(dir, ShortRenderScene(
      "{enabled: true, width: 320, height: 240, fps: 10, frames: every, every: 5}"));
  const Result r = RunCli("run " + scene.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("video.mp4 (11 frames at 10 fps, 320x240)"), std::string::npos) << r.out;
  EXPECT_EQ(Probe(dir / "out" / "video.mp4"), "h264,320,240,yuv420p,11");
  for (const char* f : {"frame_000000.png", "frame_000005.png", "frame_000010.png"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / "frames" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "frames" / "frame_000001.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / "video.mp4.partial"));
  // Same scene, same bytes, video included.
  ASSERT_EQ(RunCli("run -q " + scene.string() + " --out " + (dir / "again").string()).code, 0);
  EXPECT_TRUE(Slurp(dir / "out" / "video.mp4") == Slurp(dir / "again" / "video.mp4"));
  fs::remove_all(dir);
}

TEST(Cli, CompareRenderWritesAVideoPerPlant) {
  const fs::path dir = TempDir("compare_render");
  const fs::path scene =
      WriteScene(dir, ShortRenderScene("{width: 320, height: 240, fps: 10, frames: none}"));
  ASSERT_EQ(RunCli("compare -q " + scene.string() + " --out " + (dir / "plain").string()).code, 0);
  EXPECT_FALSE(fs::exists(dir / "plain" / "kinematic" / "video.mp4"));
  const Result r = RunCli("compare --render " + scene.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* plant : {"kinematic", "dynamic"}) {
    const fs::path video = dir / "out" / plant / "video.mp4";
    EXPECT_NE(r.out.find(video.string() + " (11 frames at 10 fps, 320x240)"), std::string::npos) << r.out;
    EXPECT_EQ(Probe(video), "h264,320,240,yuv420p,11") << plant;
    EXPECT_FALSE(fs::exists(dir / "out" / plant / "frames")) << plant;
  }
  fs::remove_all(dir);
}

TEST(Cli, UnparseableSceneMeshIsBadInputNamingKeyAndFile) {
  const fs::path dir = TempDir("badmesh");
  std::ofstream(dir / "junk.obj") << "junk junk\n";
  const fs::path scene = WriteScene(dir,
      "name: m\nduration: 0.1\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 0}\n"
      "obstacles:\n  - shape: {type: box, mesh: junk.obj}\n    motion: {type: fixed, start: [2, 2]}\n");
  const Result r = RunCli("run --render " + scene.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("obstacles[0].shape.mesh: mesh '" + (dir / "junk.obj").string()), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "metrics.json"));
  fs::remove_all(dir);
}

TEST(Cli, RenderOffWritesNoVideo) {
  const fs::path out = TempDir("norender");
  ASSERT_EQ(RunCli("run -q --no-plots " + kScene + " --out " + out.string()).code, 0);
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_FALSE(fs::exists(out / "frames"));
  fs::remove_all(out);
}

TEST(Cli, NoPlotsFlagSkipsThem) {
  const fs::path out = TempDir("noplots");
  ASSERT_EQ(RunCli("run -q --no-plots " + kScene + " --out " + out.string()).code, 0);
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_FALSE(fs::exists(out / "plots"));
  fs::remove_all(out);
}

TEST(Cli, DynamicCollisionReportsPartPointAndImpulse) {
  const fs::path out = TempDir("dyn_hit");
  const std::string scene =
      std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/dynamic-parked-on-line-none.yaml";
  ASSERT_EQ(RunCli("run -q " + scene + " --out " + out.string()).code, 0);
  const std::string metrics = Slurp(out / "metrics.json");
  EXPECT_NE(metrics.find("\"robot_part\": \"chassis\""), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"impulse\": "), std::string::npos);
  EXPECT_NE(metrics.find("\"point\": ["), std::string::npos);
  fs::remove_all(out);
}

// Both plants report a collision with the same fields; the kinematic plant has no impulse.
TEST(Cli, KinematicCollisionReportsPartAndPointWithoutImpulse) {
  const fs::path out = TempDir("kin_hit");
  const std::string scene = std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/parked-on-line-none.yaml";
  const Result r = RunCli("run " + scene + " --no-plots --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(chassis at ("), std::string::npos) << r.out;
  const std::string metrics = Slurp(out / "metrics.json");
  EXPECT_NE(metrics.find("\"robot_part\": \"chassis\""), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"impulse\": null"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("\"point\": ["), std::string::npos);
  fs::remove_all(out);
}

// A run directory describes itself: scene.yaml is the scene as it ran (after --set), and
// running it again gives the same metrics.
TEST(Cli, ARunDirectoryHoldsTheEffectiveScene) {
  const fs::path out = TempDir("effective");
  ASSERT_EQ(RunCli("run -q --no-plots " + kScene + " --set duration=3 --out " + (out / "a").string()).code, 0);
  const std::string scene = Slurp(out / "a" / "scene.yaml");
  EXPECT_NE(scene.find("duration: 3"), std::string::npos) << scene;
  ASSERT_EQ(RunCli("run -q --no-plots " + (out / "a" / "scene.yaml").string() + " --out " + (out / "b").string()).code, 0);
  EXPECT_EQ(Slurp(out / "b" / "metrics.json"), Slurp(out / "a" / "metrics.json"));
  EXPECT_EQ(Slurp(out / "b" / "scene.yaml"), scene);
  fs::remove_all(out);
}

TEST(Cli, NoObstacleClearanceIsNoneOnTheConsoleAndNullInJson) {
  const fs::path dir = TempDir("no_obstacles");
  const fs::path scene = WriteScene(dir, "name: empty\nduration: 1\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 0}\n");
  const Result r = RunCli("run --no-plots " + scene.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("min clearance   none (no obstacles"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
  EXPECT_NE(Slurp(dir / "out" / "metrics.json").find("\"min_clearance\": null"), std::string::npos);
  // With plots: the clearance figure says so on an empty frame (gnuplot refused `plot NaN`).
  const Result plotted = RunCli("run -q " + scene.string() + " --out " + (dir / "plotted").string());
  ASSERT_EQ(plotted.code, 0) << plotted.out;
  EXPECT_TRUE(fs::exists(dir / "plotted" / "plots" / "clearance.png"));
  fs::remove_all(dir);
}

// Progress: off a terminal nothing unless --progress; --quiet silences everything.
TEST(Cli, ProgressIsShownWhenForcedAndNeverWhenQuiet) {
  const fs::path out = TempDir("progress");
  const Result plain = RunCli("run --no-plots " + kScene + " --out " + (out / "a").string());
  ASSERT_EQ(plain.code, 0) << plain.out;
  EXPECT_EQ(plain.out.find("simulating"), std::string::npos) << plain.out;
  const Result forced = RunCli("run --no-plots --progress " + kScene + " --out " + (out / "b").string());
  ASSERT_EQ(forced.code, 0) << forced.out;
  EXPECT_NE(forced.out.find("simulating"), std::string::npos) << forced.out;
  EXPECT_NE(forced.out.find("100%  10 / 10 s"), std::string::npos) << forced.out;
  const Result quiet = RunCli("run -q --no-plots --progress " + kScene + " --out " + (out / "c").string());
  ASSERT_EQ(quiet.code, 0);
  EXPECT_EQ(quiet.out, "");
  const Result check = RunCli("check --progress " + std::string(TESTBED_SOURCE_DIR) +
                              "/scenes/regression/head-on-none.yaml");
  EXPECT_NE(check.out.find("head-on-none ["), std::string::npos) << check.out;
  fs::remove_all(out);
}

// overlay draws runs read back from their directories, labelled by scene name.
TEST(Cli, OverlayDrawsSeveralRunsFromTheirDirectories) {
  const fs::path out = TempDir("overlay");
  const std::string paper = std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/";
  for (const char* name : {"fixed-near-goal-lqr", "fixed-near-goal-ppf"}) {
    ASSERT_EQ(RunCli("run -q --no-plots " + paper + name + ".yaml --out " + (out / name).string()).code, 0);
  }
  const Result r = RunCli("overlay " + (out / "fixed-near-goal-lqr").string() + " " +
                          (out / "fixed-near-goal-ppf").string() + " --out " + (out / "both").string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"route.png", "route.pdf", "clearance.svg", "input.png", "route.gp", "run_1.dat"}) {
    EXPECT_TRUE(fs::exists(out / "both" / f)) << f;
  }
  const std::string route = Slurp(out / "both" / "route.gp");
  EXPECT_NE(route.find("robot (fixed-near-goal-lqr)"), std::string::npos);
  EXPECT_NE(route.find("robot (fixed-near-goal-ppf)"), std::string::npos);
  EXPECT_NE(route.find("contact point (fixed-near-goal-ppf)"), std::string::npos);  // read from metrics.json
  EXPECT_NE(route.find("overlay of 2 runs"), std::string::npos);
  // trajectory.csv's last row, the run's end (empty input cells), is read back and drawn.
  const std::string traj = Slurp(out / "fixed-near-goal-ppf" / "trajectory.csv");
  const std::string last_row = traj.substr(traj.rfind('\n', traj.size() - 2) + 1);
  ASSERT_NE(last_row.find(",,,,"), std::string::npos) << last_row;
  const std::string series = Slurp(out / "both" / "run_1.dat");
  const std::string last_point = series.substr(series.rfind('\n', series.size() - 2) + 1);
  EXPECT_EQ(last_point.substr(0, last_point.find(' ')), last_row.substr(0, last_row.find(',')));
  EXPECT_NE(last_point.find(" nan nan nan nan "), std::string::npos) << last_point;

  // One run overlaid alone shows the map of its own route figure: the obstacles until the
  // robot first reached the goal (reach_time read back from metrics.json).
  ASSERT_EQ(RunCli("run -q " + paper + "constant-velocity-ppf-cbf.yaml --out " + (out / "cbf").string()).code, 0);
  ASSERT_EQ(RunCli("overlay -q " + (out / "cbf").string() + " --out " + (out / "cbf-alone").string()).code, 0);
  const auto ranges = [](const std::string& gp) {
    const size_t from = gp.find("set xrange");
    return gp.substr(from, gp.find('\n', gp.find("set yrange")) - from);
  };
  const std::string own = Slurp(out / "cbf" / "plots" / "route.gp");
  ASSERT_NE(own.find("set yrange"), std::string::npos);
  EXPECT_EQ(ranges(Slurp(out / "cbf-alone" / "route.gp")), ranges(own));

  // An end row that is not the last: bad input naming the row.
  fs::copy(out / "fixed-near-goal-ppf", out / "two-ends", fs::copy_options::recursive);
  {
    std::ofstream(out / "two-ends" / "trajectory.csv", std::ios::app) << last_row;
  }
  const Result two = RunCli("overlay " + (out / "two-ends").string() + " --out " + (out / "bad").string());
  EXPECT_EQ(two.code, 2) << two.out;
  EXPECT_NE(two.out.find("empty input cells, which only the last row (the run's end) may have"), std::string::npos)
      << two.out;
  // An end row with some input cells filled: the empty one is named.
  {
    std::ofstream(out / "two-ends" / "trajectory.csv", std::ios::trunc)
        << traj.substr(0, traj.size() - last_row.size())
        << std::string(last_row).replace(last_row.find(",,,,"), 4, ",1,,,");
  }
  const Result half = RunCli("overlay " + (out / "two-ends").string() + " --out " + (out / "bad").string());
  EXPECT_EQ(half.code, 2) << half.out;
  EXPECT_NE(half.out.find("column omega_cmd: '' is not a number"), std::string::npos) << half.out;

  // Not a run directory, or one without its trajectory: bad input, nothing written.
  const Result bad = RunCli("overlay " + out.string() + " --out " + (out / "bad").string());
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("scene.yaml"), std::string::npos) << bad.out;
  ASSERT_EQ(RunCli("run -q --no-plots " + paper + "circular-ppf.yaml --set output.trajectory=false --out " +
                   (out / "notraj").string()).code, 0);
  const Result notraj = RunCli("overlay " + (out / "notraj").string() + " --out " + (out / "bad").string());
  EXPECT_EQ(notraj.code, 2) << notraj.out;
  EXPECT_NE(notraj.out.find("output.trajectory: false"), std::string::npos) << notraj.out;
  EXPECT_FALSE(fs::exists(out / "bad"));
  fs::remove_all(out);
}

TEST(Cli, CompareWritesBothRunsAndTheComparison) {
  const fs::path out = TempDir("compare");
  const Result r = RunCli("compare " + kScene + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("deviation"), std::string::npos) << r.out;
  for (const char* plant : {"kinematic", "dynamic"}) {
    EXPECT_TRUE(fs::exists(out / plant / "metrics.json")) << plant;
    EXPECT_TRUE(fs::exists(out / plant / "trajectory.csv")) << plant;
  }
  const std::string c = Slurp(out / "comparison.json");
  for (const char* key : {"\"position_deviation\"", "\"heading_deviation\"", "\"rms\"",
                          "\"reach_time_difference\"", "\"path_length_difference\"",
                          "\"max_abs_input_difference\"", "\"collision_outcome\""}) {
    EXPECT_NE(c.find(key), std::string::npos) << key;
  }
  EXPECT_TRUE(fs::exists(out / "plots" / "route.png"));
  EXPECT_EQ(RunCli("compare /nonexistent.yaml").code, 2);
  fs::remove_all(out);
}

TEST(Cli, BadSceneNamesFileLineAndKeyAndExitsTwo) {
  const fs::path dir = TempDir("bad");
  const fs::path scene = WriteScene(dir, "name: bad\nduraton: 5\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 0}\n");
  const Result r = RunCli("run " + scene.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(scene.string() + ":2:1: duraton:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did you mean 'duration'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));  // nothing half-written
  fs::remove_all(dir);
}

TEST(Cli, CheckReportsEachFailedExpectation) {
  const fs::path dir = TempDir("check");
  const fs::path scene = WriteScene(dir,
      "name: must-fail\nduration: 3\nstart: {x: 0, y: 0}\ngoal: {x: 6, y: 0}\n"
      "obstacles:\n  - name: parked\n    motion: {type: fixed, start: [1.2, 0]}\n"
      "controller: {type: sdre, cost: none}\n"
      "expect:\n  collision: false\n  reach_within: 0.2\n");
  const Result r = RunCli("check " + scene.string());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("FAIL " + scene.string() + ": expected collision: false, got collided with 'parked'"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("expected reach_within: 0.2 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 scene(s), 1 failed"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// --set and --unset: the effective scene is what runs, and scene_hash is its hash.
TEST(Cli, SetChangesTheRunAndItsSceneHash) {
  const fs::path a = TempDir("set_a"), b = TempDir("set_b");
  ASSERT_EQ(RunCli("run -q --no-plots " + kScene + " --out " + a.string()).code, 0);
  const Result r = RunCli("run -q --no-plots " + kScene + " --set duration=2 --set 'controller={type: lqr}' --out " +
                          b.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string ma = Slurp(a / "metrics.json"), mb = Slurp(b / "metrics.json");
  EXPECT_NE(mb.find("\"controller\": \"lqr\""), std::string::npos) << mb;
  EXPECT_NE(mb.find("\"simulated_time\": 2"), std::string::npos) << mb;
  const auto hash = [](const std::string& m) { return m.substr(m.find("\"scene_hash\""), 32); };
  EXPECT_NE(hash(ma), hash(mb));
  // --no-plots is `--set output.plots=false`: part of the effective scene.
  const std::string exported =
      RunCli("export " + kScene + " --set output.plots=false --set duration=2 --set 'controller={type: lqr}'").out;
  EXPECT_NE(exported.find(hash(mb).substr(15, 16)), std::string::npos) << exported;
  fs::remove_all(a);
  fs::remove_all(b);
}

// The exported scene runs to the same bytes, scene_hash included.
TEST(Cli, ExportedSceneReproducesTheRun) {
  const fs::path dir = TempDir("export");
  const Result e = RunCli("export " + kScene + " --plant dynamic --set obstacles[0].motion.velocity=[-0.1,-0.3]");
  ASSERT_EQ(e.code, 0) << e.out;
  std::ofstream(dir / "effective.yaml") << e.out;
  ASSERT_EQ(RunCli("run -q --no-plots " + kScene + " --plant dynamic --set obstacles[0].motion.velocity=[-0.1,-0.3]"
                   " --out " + (dir / "a").string()).code, 0);
  ASSERT_EQ(RunCli("run -q --no-plots " + (dir / "effective.yaml").string() + " --out " + (dir / "b").string()).code, 0);
  for (const char* f : {"metrics.json", "trajectory.csv"}) {
    const std::string x = Slurp(dir / "a" / f);
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_TRUE(x == Slurp(dir / "b" / f)) << f << " differs between the run and its exported scene";
  }
  // Exporting the export changes nothing but the comment line naming the file.
  const Result again = RunCli("export " + (dir / "effective.yaml").string());
  EXPECT_EQ(again.out.substr(again.out.find('\n')), e.out.substr(e.out.find('\n')));
  fs::remove_all(dir);
}

TEST(Cli, BadOverrideNamesTheOptionAndWritesNothing) {
  const fs::path dir = TempDir("bad_set");
  const Result r = RunCli("run " + kScene + " --set controller.R=[5,0] --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("error: --set controller.R=[5,0] (column 23): controller.R[1]: must be > 0"), std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const Result u = RunCli("run " + kScene + " --unset controler --out " + (dir / "out").string());
  EXPECT_EQ(u.code, 2) << u.out;
  EXPECT_NE(u.out.find("--unset controler (column 9): controler: the scene format has no key 'controler' "
                       "(did you mean 'controller'?)"),
            std::string::npos) << u.out;
  const Result p = RunCli("compare " + kScene + " --set dynamics.wheel_mass=5 --out " + (dir / "out").string());
  EXPECT_EQ(p.code, 2) << p.out;  // compare checks the dynamic plant's rules before running
  EXPECT_NE(p.out.find("dynamics.wheel_mass: four wheels of 5 kg"), std::string::npos) << p.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// `--set KEY VALUE` (a blank for the '='): the option is named as given, before the word
// after it is taken for another argument, on every command that takes --set.
TEST(Cli, SetWithoutEqualsSaysExpectedKeyValue) {
  const fs::path dir = TempDir("set_no_equals");
  const std::string out = " --out " + (dir / "out").string();
  for (const std::string command : {"run", "check", "compare", "export"}) {
    const std::string args = command + " " + kScene + (command == "export" ? "" : out);
    const Result split = RunCli(args + " --set controller.cost ppf");
    EXPECT_EQ(split.code, 2) << command << ": " << split.out;
    EXPECT_NE(split.out.find("error: --set 'controller.cost': expected KEY=VALUE (e.g. --set controller.cost=VALUE)"),
              std::string::npos) << command << ": " << split.out;
    const Result quoted = RunCli(args + " --set 'controller.cost ppf'");
    EXPECT_EQ(quoted.code, 2) << command << ": " << quoted.out;
    EXPECT_NE(quoted.out.find("error: --set 'controller.cost ppf': expected KEY=VALUE (e.g. --set controller.cost=ppf)"),
              std::string::npos) << command << ": " << quoted.out;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(Cli, CheckAppliesOverridesToEveryScene) {
  const std::string dir = std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/";
  const Result r = RunCli("check " + dir + "head-on-none.yaml " + dir + "offset-obstacle-none.yaml"
                          " --set duration=0.5 --set 'expect={reach_within: 0.4}'");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("2 scene(s), 2 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("head-on-none.yaml: expected reach_within: 0.4 s"), std::string::npos) << r.out;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Outputs stay where they are told, and never replace what the testbed did not write.

namespace {

const std::string kShortScene = std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/head-on-none.yaml";

TEST(CliOutputs, RefusesADirectoryItDidNotWriteAndWritesNothing) {
  const fs::path out = TempDir("foreign");
  std::ofstream(out / "thesis.tex") << "precious";
  const Result r = RunCli("run -q " + kShortScene + " --no-plots --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("not empty and was not written by the testbed"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "metrics.json"));
  EXPECT_EQ(Slurp(out / "thesis.tex"), "precious");
}

TEST(CliOutputs, ARerunLeavesNoStaleFile) {
  const fs::path out = TempDir("rerun") / "run";
  ASSERT_EQ(RunCli("run -q " + kShortScene + " --out " + out.string()).code, 0);
  ASSERT_TRUE(fs::exists(out / "plots" / "route.svg"));
  ASSERT_TRUE(fs::exists(out / ".testbed-output"));
  const Result r = RunCli("run -q " + kShortScene + " --no-plots --set output.trajectory=false --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_FALSE(fs::exists(out / "plots"));           // from the first run
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));  // likewise
  for (const fs::directory_entry& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename(), "run") << "left beside the outputs: " << e.path();
  }
}

// The attack of the reliability issue: a crafted mark lists paths outside --out.
TEST(CliOutputs, ACraftedMarkDeletesNothingAndIsBadInput) {
  const fs::path dir = TempDir("crafted");
  std::ofstream(dir / "victim.txt") << "precious";
  fs::create_directories(dir / "o");
  std::ofstream(dir / "o" / ".testbed-output") << "#\n../victim.txt\n" << (dir / "victim.txt").string() << "\n";
  const Result r = RunCli("run " + kShortScene + " --out " + (dir / "o").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find((dir / "o" / ".testbed-output").string() + ":2: '../victim.txt' is not a path inside"),
            std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("scene head-on"), std::string::npos) << "simulated: " << r.out;
  EXPECT_EQ(Slurp(dir / "victim.txt"), "precious");
  EXPECT_FALSE(fs::exists(dir / "o" / "metrics.json"));
  EXPECT_FALSE(fs::exists(dir / ".o.testbed-staging"));
}

TEST(CliOutputs, HiddenSiblingNamesAreRefusedAsOutputDirectories) {
  const fs::path dir = TempDir("sibling-names");
  for (const std::string out : {".a.testbed-staging", ".a.testbed-old", "x.testbed-staging"}) {
    const Result r = RunCli("run -q " + kShortScene + " --out " + (dir / out).string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("cannot be used: its name"), std::string::npos) << r.out;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(CliOutputs, AUserFileInTheOutputDirectoryStaysAtItsPath) {
  const fs::path out = TempDir("user-file") / "run";
  ASSERT_EQ(RunCli("run -q " + kShortScene + " --out " + out.string()).code, 0);
  std::ofstream(out / "notes.txt") << "mine";
  for (int k = 0; k < 2; ++k) {
    const Result r = RunCli("run -q " + kShortScene + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(r.out, "") << "a warning: " << r.out;
    EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
  }
  fs::create_directories(out / "frames");
  std::ofstream(out / "frames" / "mine.png") << "mine";
  const Result r = RunCli("run -q " + kShortScene + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find((out / "frames").string() + "' is not the testbed's"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(out / "frames" / "mine.png"), "mine");
}

// While a run writes a directory (its staging locked), every command that writes one
// refuses it at once; once the lock is gone they run.
TEST(CliOutputs, EveryCommandRefusesADirectoryAnotherRunIsWriting) {
  const fs::path dir = TempDir("busy");
  const fs::path out = dir / "head-on-none";
  ASSERT_EQ(RunCli("run -q " + kShortScene + " --no-plots --out " + out.string()).code, 0);
  const fs::path staging = dir / ".head-on-none.testbed-staging";
  fs::create_directories(staging);
  std::ofstream(staging / ".testbed-staging") << "head-on-none\n";
  const int fd = open(staging.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);
  const std::vector<std::string> commands = {
      "run -q " + kShortScene + " --out " + out.string(),
      "compare -q " + kShortScene + " --no-plots --out " + out.string(),
      "check " + kShortScene + " --out " + dir.string(),
      "overlay -q " + out.string() + " --out " + out.string(),
  };
  for (const std::string& c : commands) {
    const Result r = RunCli(c);
    EXPECT_EQ(r.code, 2) << c << ": " << r.out;
    EXPECT_NE(r.out.find("another run is writing '" + out.string() + "'"), std::string::npos) << c << ": " << r.out;
  }
  close(fd);  // the "run" ended (killed): its staging is a leftover now
  EXPECT_EQ(RunCli(commands[0]).code, 0);
  EXPECT_FALSE(fs::exists(staging));
}

// Two real runs into one --out, the second started while the first simulates.
TEST(CliOutputs, TheSecondOfTwoConcurrentRunsRefusesAndTheFirstCompletes) {
  const fs::path dir = TempDir("concurrent");
  const fs::path out = dir / "o";
  const std::string args = "run -q " + kShortScene + " --no-plots --set output.trajectory=false --set duration=3000 "
                           "--out " + out.string();
  const std::string first = "(" + std::string(TESTBED_CLI) + " " + args + "; echo $? > " + (dir / "code").string() +
                            ") > " + (dir / "log").string() + " 2>&1 &";
  ASSERT_EQ(std::system(first.c_str()), 0);
  const fs::path staging = dir / ".o.testbed-staging";
  for (int k = 0; k < 2000 && !fs::exists(staging / ".testbed-staging"); ++k) usleep(5000);
  ASSERT_TRUE(fs::exists(staging)) << Slurp(dir / "log");
  const Result second = RunCli(args);
  EXPECT_EQ(second.code, 2) << second.out;
  EXPECT_NE(second.out.find("another run is writing"), std::string::npos) << second.out;
  for (int k = 0; k < 12000 && !fs::exists(dir / "code"); ++k) usleep(5000);
  usleep(20000);  // the code written whole
  EXPECT_EQ(Slurp(dir / "code"), "0\n") << Slurp(dir / "log");
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
  EXPECT_FALSE(fs::exists(staging));
}

TEST(CliOutputs, CheckRefusesTwoScenesOfOneNameBeforeRunningAny) {
  const fs::path out = TempDir("same-name") / "out";
  const Result r = RunCli("check " + kShortScene + " " + kShortScene + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is also the name of"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

// The refusal points at the second scene's name: its `name` key, or the override that set it.
TEST(CliOutputs, CheckPlacesADuplicateNameAtTheSecondScenesName) {
  const fs::path dir = TempDir("same-name-place");
  const std::string places = "start: {x: 0, y: 0}\ngoal: {x: 1, y: 0}\n";
  std::ofstream(dir / "a.yaml") << "name: same\n" << places;
  std::ofstream(dir / "b.yaml") << "description: b\n\nname: same\n" << places;
  std::ofstream(dir / "c.yaml") << "{description: c, name: same, start: {x: 0, y: 0}, goal: {x: 1, y: 0}}\n";
  const std::string a = (dir / "a.yaml").string(), b = (dir / "b.yaml").string(), c = (dir / "c.yaml").string();
  const std::string out = " --out " + (dir / "out").string();
  Result r = RunCli("check " + a + " " + b + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("error: " + b + ":3:1: name: scene name 'same' is also the name of " + a +
                       "; with --out each scene writes to DIR/<name>"),
            std::string::npos) << r.out;
  r = RunCli("check " + a + " " + c + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("error: " + c + ":1:18: name: scene name 'same'"), std::string::npos) << r.out;
  r = Capture("cat " + b + " | " + TESTBED_CLI + " check " + a + " -" + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("error: <stdin>:3:1: name: scene name 'same' is also the name of " + a), std::string::npos)
      << r.out;
  // Every scene gets the override's name: the option is what made them one.
  std::ofstream(dir / "b.yaml") << "name: b\n" << places;
  r = RunCli("check " + a + " " + b + " --set name=other" + out);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("error: --set name=other (column 12): name: scene name 'other' is also the name of " + a),
            std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(CliInputs, CheckLoadsEverySceneBeforeRunningAny) {
  const fs::path dir = TempDir("check-bad-second");
  const fs::path bad = WriteScene(dir, "name: b\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\ndt: -1\n");
  const Result r = RunCli("check " + kShortScene + " " + bad.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(bad.string() + ":4:5: dt:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("PASS"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliInputs, MissingScenesAndDirectoriesGetTheTestbedsMessage) {
  const fs::path dir = TempDir("missing");
  Result r = RunCli("run " + (dir / "nope.yaml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find((dir / "nope.yaml").string() + ":1:1: <file>: no such file"), std::string::npos) << r.out;
  r = RunCli("export " + dir.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("is a directory"), std::string::npos) << r.out;
  r = RunCli("check /dev/zero");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("is not a regular file"), std::string::npos) << r.out;
}

TEST(CliInputs, ASceneFromStandardInput) {
  const Result r = Capture("printf 'name: piped\\nstart: {x: 0, y: 0}\\ngoal: {x: 1, y: 1}\\n' | " +
                           std::string(TESTBED_CLI) + " export -");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("name: \"piped\""), std::string::npos) << r.out;
  const Result bad = Capture("printf 'name: piped\\nstart: 3\\n' | " + std::string(TESTBED_CLI) + " export -");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("<stdin>:2:8: start:"), std::string::npos) << bad.out;
}

}  // namespace

namespace {

// A file-size limit (prlimit --fsize: EFBIG on the write that crosses it) at each stage
// that writes: the CSV, gnuplot's figures, ffmpeg's video. Every one is exit 1 with the
// reason, and no output directory, staging or partial file is left.
TEST(CliOutputs, AFileSizeLimitFailsTheRunAndLeavesNothing) {
  struct Case {
    const char* what;
    const char* limit;
    std::string args;
    const char* reason;
  };
  const std::string scene = std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/head-on-none.yaml";
  const std::vector<Case> cases = {
      {"csv", "60000", "", "trajectory.csv': File too large"},
      {"plots", "30000", "--set output.trajectory=false", "File too large"},
      {"video", "30000", "--set output.trajectory=false --no-plots --render --set output.render.frames=none",
       "video.mp4"},
  };
  for (const Case& c : cases) {
    const fs::path dir = TempDir(std::string("fsize-") + c.what);
    const Result r = Capture(std::string("prlimit --fsize=") + c.limit + " " + TESTBED_CLI + " run -q " + scene +
                             " " + c.args + " --out " + (dir / "run").string());
    EXPECT_EQ(r.code, 1) << c.what << ": " << r.out;
    EXPECT_NE(r.out.find(c.reason), std::string::npos) << c.what << ": " << r.out;
    EXPECT_NE(r.out.find((dir / "run").string()), std::string::npos) << c.what << ": " << r.out;
    EXPECT_TRUE(fs::is_empty(dir)) << c.what << ": left " << fs::directory_iterator(dir)->path();
  }
}

}  // namespace
