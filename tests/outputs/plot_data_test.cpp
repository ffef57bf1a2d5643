// The figures' data: θ in run_K.dat is wrapped to (−π, π] with its line broken where it
// wraps, or kept as simulated with output.plots.unwrap_heading.
#include "outputs/plot_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "controllers/bicycle_model.h"
#include "engine/simulation.h"
#include "scene/scene_loader.h"

namespace testbed::outputs {
namespace {

// Column `column` (from 1) of every row of a data file.
std::vector<double> Column(const std::string& text, int column) {
  std::vector<double> values;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string field;
    for (int c = 0; c < column; ++c) fields >> field;
    values.push_back(field == "NaN" ? std::nan("") : std::stod(field));
  }
  return values;
}

const std::string& File(const PlotData& data, const std::string& name) {
  for (const auto& [file, text] : data.files) {
    if (file == name) return text;
  }
  throw std::runtime_error("no " + name);
}

// A run whose heading turns steadily through 0.3 rad per sample: past ±π several times.
engine::RunResult Turning(const scene::Scene& scene) {
  engine::RunResult r = engine::RunScene(scene);
  for (size_t k = 0; k < r.trajectory.size(); ++k) {
    r.trajectory[k].state[controllers::kTheta] = 0.3 * static_cast<double>(k) - 1.0;
  }
  return r;
}

TEST(PlotData, HeadingIsWrappedWithItsLineBrokenAtEachWrap) {
  scene::Scene scene = scene::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/head-on-none.yaml");
  const engine::RunResult r = Turning(scene);
  const PlotData data = MakePlotData(scene, {{"kinematic", &r}});
  const std::vector<double> t = Column(File(data, "run_0.dat"), 1), theta = Column(File(data, "run_0.dat"), 4);
  size_t breaks = 0, k = 0;
  for (size_t row = 0; row < theta.size(); ++row) {
    if (std::isnan(theta[row])) {
      ++breaks;
      EXPECT_EQ(t[row], r.trajectory[k].time);  // the break repeats the next sample
      continue;
    }
    EXPECT_GT(theta[row], -std::numbers::pi);
    EXPECT_LE(theta[row], std::numbers::pi);
    const double raw = r.trajectory[k].state[controllers::kTheta];
    EXPECT_NEAR(std::remainder(theta[row] - raw, 2 * std::numbers::pi), 0.0, 1e-9) << row;
    ++k;
  }
  EXPECT_EQ(k, r.trajectory.size());
  // One break each time the raw heading passes an odd multiple of π.
  const double last = r.trajectory.back().state[controllers::kTheta];
  EXPECT_EQ(breaks, static_cast<size_t>(std::floor((last + std::numbers::pi) / (2 * std::numbers::pi))));
  EXPECT_GE(breaks, 2u);

  scene.output.plots.unwrap_heading = true;
  const PlotData raw = MakePlotData(scene, {{"kinematic", &r}});
  const std::vector<double> unwrapped = Column(File(raw, "run_0.dat"), 4);
  ASSERT_EQ(unwrapped.size(), r.trajectory.size());
  for (size_t i = 0; i < unwrapped.size(); ++i) EXPECT_EQ(unwrapped[i], r.trajectory[i].state[controllers::kTheta]);
}

}  // namespace
}  // namespace testbed::outputs
