// Plots: every paper scene gives valid PNG and SVG figures of the size asked for; the
// gnuplot program names what it draws; a missing gnuplot is a clear error and leaves no
// figure behind; bad calls are refused.
#include "outputs/run_plots.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "outputs/number_text.h"
#include "scene/scene_loader.h"
#include "tests/test_files.h"

namespace testbed::outputs {
namespace {

using engine::ControlSample;
using scene::LoadScene;
using engine::RunResult;
using engine::RunScene;
using scene::Scene;

namespace fs = std::filesystem;

using testbed::testing_files::Slurp;

fs::path TempDir(const std::string& name) { return testbed::testing_files::FreshDir("plots", name, false); }

// Width and height from a PNG's IHDR chunk; (0, 0) when it is not a PNG.
std::pair<unsigned, unsigned> PngSize(const std::string& png) {
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  if (png.size() < 24 || png.compare(0, 8, kSignature) != 0 || png.compare(12, 4, "IHDR") != 0) {
    return {0, 0};
  }
  const auto be32 = [&png](size_t at) {
    unsigned v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

void ExpectValidFigures(const fs::path& dir, const std::string& scene) {
  for (const std::string& name : PlotNames()) {
    const std::string png = Slurp(dir / (name + ".png"));
    const auto [width, height] = PngSize(png);
    EXPECT_EQ(width, 1000u) << scene << " " << name;
    if (name != "route") {
      EXPECT_EQ(height, 800u) << scene << " " << name;  // the route's fits the map
    }
    EXPECT_GE(height, 300u) << scene << " " << name;
    EXPECT_GT(png.size(), 5000u) << scene << " " << name;  // not an empty canvas
    const std::string svg = Slurp(dir / (name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << scene << " " << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << scene << " " << name;
    const std::string pdf = Slurp(dir / (name + ".pdf"));
    EXPECT_EQ(pdf.substr(0, 5), "%PDF-") << scene << " " << name;
    EXPECT_NE(pdf.find("/CreationDate (D:20000101000000"), std::string::npos) << scene << " " << name;
    EXPECT_TRUE(fs::exists(dir / (name + ".gp"))) << scene << " " << name;
  }
  EXPECT_TRUE(fs::exists(dir / "run_0.dat"));
}

TEST(RunPlots, EveryPaperSceneGivesValidFigures) {
  const fs::path paper = fs::path(TESTBED_SOURCE_DIR) / "scenes" / "paper";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(paper)) {
    const Scene scene = LoadScene(entry.path().string());
    const RunResult r = RunScene(scene);
    const fs::path dir = TempDir(scene.name);
    const auto files = WritePlots(scene, {{"kinematic", &r}}, dir);
    for (const fs::path& f : files) EXPECT_TRUE(fs::exists(f)) << f;
    EXPECT_GE(files.size(), 4 * PlotNames().size());  // 3 formats and the script each, data
    ExpectValidFigures(dir, scene.name);
    EXPECT_FALSE(fs::exists(dir.string() + ".partial")) << "scratch directory left behind";
    fs::remove_all(dir);
    ++count;
  }
  EXPECT_GE(count, 12);
}

std::string AllScripts(const Scene& scene, const std::vector<PlotRun>& runs) {
  std::string all;
  for (const auto& [name, text] : PlotScripts(scene, runs)) all += text;
  return all;
}

TEST(RunPlots, ScriptsDrawRouteMarksLimitsAndEveryRun) {
  Scene scene = LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/parked-on-line-none.yaml");
  const RunResult r = RunScene(scene);
  ASSERT_TRUE(r.metrics.collision);
  const std::string gp = AllScripts(scene, {{"kinematic", &r}, {"dynamic", &r}});
  for (const char* piece : {"'route.'.fmt", "'position.'.fmt", "'state.'.fmt", "'input.'.fmt", "'clearance.'.fmt",
                            "title 'start'", "title 'goal'", "contact point (kinematic)", "contact point (dynamic)",
                            "'obstacle paths'", "run_0.dat", "run_1.dat", "robot (kinematic)", "robot (dynamic)",
                            "set size ratio -1", "obstacles at the first contact", "outline at the first contact",
                            "obstacle_names.dat", "robot_marks_0.dat", "robot_marks_1.dat", "title 'limit'",
                            "commanded (kinematic)", "contact (0 m)",
                            "first contact: ", "pdfcairo"}) {
    EXPECT_NE(gp.find(piece), std::string::npos) << piece;
  }
  // Every panel with a ±limit line reaches at least 10% past it (a, ω, v, φ); the others
  // autoscale.
  for (const double limit : {scene.robot.max_accel, scene.robot.max_steer_rate, scene.robot.max_speed,
                             scene.robot.max_steer}) {
    const std::string range = "set yrange [*<" + NumberText(-1.1 * limit) + ":" + NumberText(1.1 * limit) + "<*]";
    EXPECT_NE(gp.find(range), std::string::npos) << range;
  }
  EXPECT_NE(gp.find("set ylabel 'x (m)'\n  set xlabel 't (s)'\n  set yrange [*:*]\n"), std::string::npos);
  // Restylable where they lie: no absolute path, no change of directory.
  EXPECT_EQ(gp.find("cd '"), std::string::npos);
  EXPECT_EQ(gp.find("'/"), std::string::npos);
}

// With a safety filter the input figure also draws the nominal law's input (run_K.dat's
// columns 12 and 13, what the filter was given); without one it does not.
TEST(RunPlots, TheInputFigureShowsTheNominalInputWithAFilter) {
  const Scene filtered = LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/head-on-cbf.yaml");
  const RunResult r = RunScene(filtered);
  const auto scripts = PlotScripts(filtered, {{"kinematic", &r}});
  const std::string input = std::find_if(scripts.begin(), scripts.end(), [](const auto& s) { return s.first == "input"; })->second;
  for (const char* piece : {"'run_0.dat' u 1:12 w l lw 1 dt 3", "'run_0.dat' u 1:13 w l lw 1 dt 3",
                            "nominal, before the filter (kinematic)", "nominal, before the filter, dotted"}) {
    EXPECT_NE(input.find(piece), std::string::npos) << piece;
  }
  // The filter did change the input somewhere, and the columns hold the law's own.
  bool changed = false;
  for (const engine::ControlSample& s : r.trajectory) changed = changed || s.nominal != s.commanded;
  EXPECT_TRUE(changed);
  const fs::path dir = TempDir("nominal");
  WritePlots(filtered, {{"kinematic", &r}}, dir);
  std::istringstream rows(Slurp(dir / "run_0.dat"));
  std::string line;
  std::getline(rows, line);
  std::istringstream fields(line);
  std::vector<std::string> columns;
  for (std::string f; fields >> f;) columns.push_back(f);
  ASSERT_EQ(columns.size(), 13u) << line;
  EXPECT_EQ(columns[11], NumberText(r.trajectory.front().nominal[0])) << line;
  EXPECT_EQ(columns[12], NumberText(r.trajectory.front().nominal[1])) << line;
  fs::remove_all(dir);

  const Scene bare = LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/head-on-none.yaml");
  const RunResult b = RunScene(bare);
  EXPECT_EQ(AllScripts(bare, {{"kinematic", &b}}).find("nominal"), std::string::npos);
}

// Names print as written: gnuplot's enhanced text would make `_a` a subscript (an SVG
// <tspan>) in the obstacle's label and in the first-contact label.
TEST(RunPlots, ObstacleNamesPrintLiterally) {
  Scene scene = LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/parked-on-line-none.yaml");
  scene.obstacles.at(0).name = "walker_a";
  scene.output.plots.formats = {scene::PlotFormat::kSvg};
  const RunResult r = RunScene(scene);
  ASSERT_TRUE(r.metrics.collision);
  const fs::path dir = TempDir("literal_names");
  WritePlots(scene, {{"kinematic", &r}}, dir);
  EXPECT_NE(Slurp(dir / "route.svg").find(">walker_a</text>"), std::string::npos);
  EXPECT_NE(Slurp(dir / "clearance.svg").find("first contact: walker_a (kinematic)</text>"), std::string::npos);
  fs::remove_all(dir);
}

// Same run, same figures: PDFs too (cairo's creation date is overwritten), and the scripts
// left beside them redraw the same PNG.
TEST(RunPlots, FiguresAreTheSameBytesAndTheirScriptsRedrawThem) {
  const Scene scene = LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/circular-ppf.yaml");
  const RunResult r = RunScene(scene);
  const fs::path a = TempDir("same_a"), b = TempDir("same_b");
  WritePlots(scene, {{"kinematic", &r}}, a);
  WritePlots(scene, {{"kinematic", &r}}, b);
  for (const std::string& name : PlotNames()) {
    for (const char* ext : {".png", ".svg", ".pdf", ".gp"}) {
      EXPECT_EQ(Slurp(a / (name + ext)), Slurp(b / (name + ext))) << name << ext;
    }
  }
  const std::string png = Slurp(a / "route.png");
  fs::remove(a / "route.png");
  ASSERT_EQ(std::system(("cd '" + a.string() + "' && gnuplot route.gp 2>/dev/null").c_str()), 0);
  EXPECT_EQ(Slurp(a / "route.png"), png);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(RunPlots, OnlyTheFormatsAskedForAreWritten) {
  Scene scene = LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/offset-obstacle-none.yaml");
  scene.output.plots.formats = {scene::PlotFormat::kSvg};
  scene.output.plots.width = 640;
  scene.output.plots.height = 480;
  const RunResult r = RunScene(scene);
  const fs::path dir = TempDir("svg_only");
  WritePlots(scene, {{"kinematic", &r}}, dir);
  for (const std::string& name : PlotNames()) {
    EXPECT_TRUE(fs::exists(dir / (name + ".svg"))) << name;
    EXPECT_FALSE(fs::exists(dir / (name + ".png"))) << name;
    EXPECT_FALSE(fs::exists(dir / (name + ".pdf"))) << name;
  }
  EXPECT_NE(Slurp(dir / "state.svg").find("width=\"640\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(RunPlots, MissingGnuplotIsAClearErrorAndWritesNothing) {
  const Scene scene = LoadScene(std::string(TESTBED_SOURCE_DIR) +
                                "/scenes/regression/offset-obstacle-none.yaml");
  const RunResult r = RunScene(scene);
  const fs::path dir = TempDir("nognuplot");
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  try {
    WritePlots(scene, {{"kinematic", &r}}, dir);
    ADD_FAILURE() << "no error without gnuplot";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("apt-get install gnuplot-nox"), std::string::npos)
        << e.what();
  }
  setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(fs::exists(dir / "route.png"));
  EXPECT_FALSE(fs::exists(dir.string() + ".partial"));
  fs::remove_all(dir);
}

TEST(RunPlots, RefusesNoRunsAndEmptyRuns) {
  const Scene scene;
  EXPECT_THROW(WritePlots(scene, {}, TempDir("none")), std::invalid_argument);
  const RunResult empty;
  EXPECT_THROW(WritePlots(scene, {{"x", &empty}}, TempDir("empty")), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::outputs
