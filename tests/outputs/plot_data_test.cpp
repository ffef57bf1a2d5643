// The figures' data: θ in run_K.dat is wrapped to (−π, π] with its line broken where it
// wraps, or kept as simulated with output.plots.unwrap_heading; time marks at the same
// instants on the robot's path as on the obstacles'.
#include "outputs/plot_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/robot_geometry.h"
#include "engine/simulation.h"
#include "scene/robot_config.h"
#include "scene/scene_loader.h"
#include "scene/view_region.h"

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

using engine::ControlSample;

// A run whose heading turns steadily through 0.3 rad per sample: past ±π several times
// (its end, whose heading would not follow, left out).
engine::RunResult Turning(const scene::Scene& scene) {
  engine::RunResult r = engine::RunScene(scene);
  r.end.reset();
  for (size_t k = 0; k < r.trajectory.size(); ++k) {
    r.trajectory[k].state[controllers::kTheta] = 0.3 * static_cast<double>(k) - 1.0;
  }
  return r;
}

TEST(PlotData, HeadingIsWrappedWithItsLineBrokenAtEachWrap) {
  scene::Scene scene = scene::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/regression/head-on-none.yaml");
  const engine::RunResult r = Turning(scene);
  const PlotData data = MakePlotData(scene, {{"kinematic", &r}});
  const std::vector<double> t = Column(data.File("run_0.dat"), 1), theta = Column(data.File("run_0.dat"), 4);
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
  const std::vector<double> unwrapped = Column(raw.File("run_0.dat"), 4);
  ASSERT_EQ(unwrapped.size(), r.trajectory.size());
  for (size_t i = 0; i < unwrapped.size(); ++i) EXPECT_EQ(unwrapped[i], r.trajectory[i].state[controllers::kTheta]);
}

// The figures draw a run to its end (t = duration): the last row of run_0.dat is the end's
// state with NaN inputs (undrawn), the last outline is the body there, and the marks reach
// that instant.
TEST(PlotData, ARunIsDrawnToItsEnd) {
  const scene::Scene scene =
      scene::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf-cbf.yaml");
  const engine::RunResult r = engine::RunScene(scene);
  ASSERT_TRUE(r.end.has_value());
  const PlotData data = MakePlotData(scene, {{"kinematic", &r}});
  const std::string series = data.File("run_0.dat");
  const std::vector<double> t = Column(series, 1), x = Column(series, 2), a_cmd = Column(series, 7);
  ASSERT_EQ(t.size(), r.trajectory.size() + 1);
  EXPECT_EQ(t.back(), scene.duration);
  EXPECT_EQ(x.back(), r.end->state[controllers::kX]);
  EXPECT_TRUE(std::isnan(a_cmd.back()));
  EXPECT_FALSE(std::isnan(a_cmd[a_cmd.size() - 2]));
  // robot_0.dat: the outline at the start, two blank lines, the outline at the end, whose
  // first corner is the body's front left one at the end's pose.
  const std::string outlines = data.File("robot_0.dat");
  std::istringstream corner(outlines.substr(outlines.find("\n\n\n") + 3));
  double cx = 0, cy = 0;
  corner >> cx >> cy;
  const controllers::RobotGeometry g = scene::GeometryOf(scene.robot);
  const double th = r.end->state[controllers::kTheta];
  const Eigen::Vector2d centre =
      r.end->state.head<2>() + controllers::BodyCentreInAxleFrame(g).x() * Eigen::Vector2d(std::cos(th), std::sin(th));
  const Eigen::Vector2d front_left =
      centre + Eigen::Vector2d(std::cos(th) * g.body_length / 2 - std::sin(th) * g.body_width / 2,
                               std::sin(th) * g.body_length / 2 + std::cos(th) * g.body_width / 2);
  EXPECT_NEAR(cx, front_left.x(), 1e-12);
  EXPECT_NEAR(cy, front_left.y(), 1e-12);
}

// The route shows output.plots.region when given, else the run's ViewRegion (its obstacles
// until the robot first reached the goal).
TEST(PlotData, TheRouteShowsTheRegionKeyOrTheRunUntilTheGoalWasReached) {
  scene::Scene scene =
      scene::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf-cbf.yaml");
  const engine::RunResult r = engine::RunScene(scene);
  ASSERT_TRUE(r.metrics.reach_time.has_value());
  scene::ViewRegion view(scene, r.metrics.reach_time);
  for (const ControlSample& s : r.trajectory) view.Add(s.time, s.state.head<2>(), s.obstacles);
  view.Add(r.end->time, r.end->state.head<2>(), r.end->obstacles);
  const Eigen::Vector4d expected = view.Region();
  const Extent route = MakePlotData(scene, {{"kinematic", &r}}).route;
  EXPECT_EQ(Eigen::Vector4d(route.x0, route.x1, route.y0, route.y1), expected);
  scene.output.plots.region = Eigen::Vector4d(-1, 2, -3, 4);
  const Extent fixed = MakePlotData(scene, {{"kinematic", &r}}).route;
  EXPECT_EQ(Eigen::Vector4d(fixed.x0, fixed.x1, fixed.y0, fixed.y1), Eigen::Vector4d(-1, 2, -3, 4));
}

// The quoted labels of a marks file, in order.
std::vector<std::string> Labels(const std::string& text) {
  std::vector<std::string> labels;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const size_t open = line.find('"');
    labels.push_back(line.substr(open + 1, line.rfind('"') - open - 1));
  }
  return labels;
}

TEST(PlotData, TimeMarksFallAtTheSameInstantsOnTheRobotAndTheObstacles) {
  const scene::Scene scene =
      scene::LoadScene(std::string(TESTBED_SOURCE_DIR) + "/scenes/paper/constant-velocity-ppf.yaml");
  engine::RunResult r = engine::RunScene(scene);
  r.end.reset();  // the control samples alone, moved below
  const double period = scene.control_period;
  ASSERT_NEAR(r.trajectory.back().time, scene.duration - period, 1e-9);
  ASSERT_GT(scene.duration - period, 8.0);
  ASSERT_LT(scene.duration - period, 10.0);
  // The robot creeps along at 2 cm/s: a mark at every instant.
  for (ControlSample& s : r.trajectory) s.state.head<2>() = Eigen::Vector2d(0.02 * s.time, 0);
  PlotData data = MakePlotData(scene, {{"kinematic", &r}});
  // Between 8 and 10 s: steps of 5 s give 1 mark, of 2 s 4 marks.
  const std::vector<std::string> every_2s = {"2 s", "4 s", "6 s", "8 s"};
  EXPECT_EQ(Labels(data.File("obstacle_marks.dat")), every_2s);
  EXPECT_EQ(Labels(data.File("robot_marks_0.dat")), every_2s);
  // Each mark where the body was at that instant.
  std::istringstream first(data.File("robot_marks_0.dat"));
  double x = 0, y = 0;
  first >> x >> y;
  EXPECT_NEAR(x, 0.04, 1e-9);  // at t = 2 s
  EXPECT_EQ(y, 0.0);

  // Standing still (less than 1 cm between marks): no mark.
  for (auto& s : r.trajectory) s.state.head<2>() = Eigen::Vector2d(1, 1) + 1e-4 * s.state.head<2>();
  data = MakePlotData(scene, {{"kinematic", &r}});
  EXPECT_EQ(data.File("robot_marks_0.dat"), "");

  // A run of 1.95 s: steps of 0.2 s (0.5 s would give 3), labels as written.
  r.trajectory.resize(static_cast<size_t>(std::lround(1.95 / period)) + 1);
  ASSERT_NEAR(r.trajectory.back().time, 1.95, 1e-9);
  data = MakePlotData(scene, {{"kinematic", &r}});
  EXPECT_EQ(Labels(data.File("obstacle_marks.dat")),
            (std::vector<std::string>{"0.2 s", "0.4 s", "0.6 s", "0.8 s", "1 s", "1.2 s", "1.4 s", "1.6 s", "1.8 s"}));
}

}  // namespace
}  // namespace testbed::outputs
