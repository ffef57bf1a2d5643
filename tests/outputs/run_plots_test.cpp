// Plots: every paper scene gives valid PNG and SVG figures of the size asked for; the
// gnuplot program names what it draws; a missing gnuplot is a clear error and leaves no
// figure behind; bad calls are refused.
#include "outputs/run_plots.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "engine/scene_loader.h"
#include "tests/test_files.h"

namespace testbed::outputs {
namespace {

using engine::ControlSample;
using engine::LoadScene;
using engine::RunResult;
using engine::RunScene;
using engine::Scene;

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
    EXPECT_EQ(PngSize(png), (std::pair<unsigned, unsigned>{1000, 800})) << scene << " " << name;
    EXPECT_GT(png.size(), 5000u) << scene << " " << name;  // not an empty canvas
    const std::string svg = Slurp(dir / (name + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << scene << " " << name;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << scene << " " << name;
  }
}

TEST(RunPlots, EveryPaperSceneGivesValidFigures) {
  const fs::path paper = fs::path(TESTBED_SOURCE_DIR) / "scenes" / "paper";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(paper)) {
    const Scene scene = LoadScene(entry.path().string());
    const RunResult r = RunScene(scene);
    const fs::path dir = TempDir(scene.name);
    const auto files = WritePlots(scene, {{"kinematic", &r}}, dir);
    EXPECT_EQ(files.size(), 2 * PlotNames().size());
    ExpectValidFigures(dir, scene.name);
    EXPECT_FALSE(fs::exists(dir.string() + ".partial")) << "scratch directory left behind";
    fs::remove_all(dir);
    ++count;
  }
  EXPECT_GE(count, 12);
}

TEST(RunPlots, ScriptDrawsRouteMarksAndEveryRun) {
  Scene scene = LoadScene(std::string(TESTBED_SOURCE_DIR) +
                          "/scenes/regression/parked-on-line-none.yaml");
  const RunResult r = RunScene(scene);
  const std::string gp = PlotScript(scene, {{"kinematic", &r}, {"dynamic", &r}});
  for (const char* piece : {"'route.'.fmt", "'position.'.fmt", "'state.'.fmt", "'input.'.fmt",
                            "title 'start'", "title 'goal'", "title 'collision'",
                            "'obstacle paths'", "route_0.dat", "route_1.dat",
                            "robot (kinematic)", "robot (dynamic)", "set size ratio -1"}) {
    EXPECT_NE(gp.find(piece), std::string::npos) << piece;
  }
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
