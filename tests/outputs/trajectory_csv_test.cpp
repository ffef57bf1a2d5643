// trajectory.csv: one naming of columns (obstacle.<name>.<field>) that cannot clash, the
// clearance series (least and per obstacle), numbers that read back exactly.
#include "outputs/trajectory_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/simulation.h"

namespace testbed::outputs {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// A trajectory.csv read back: its header and rows of cells.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  size_t Column(const std::string& name) const {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<size_t>(at - header.begin());
  }
};

Table Read(const std::string& csv) {
  std::stringstream in(csv);
  std::string line;
  Table t;
  std::getline(in, line);
  t.header = Split(line);
  while (std::getline(in, line)) t.rows.push_back(Split(line));
  return t;
}

// check(cells, sample) for every control step's row, with the run's sample of that row.
template <class Check>
void ForEachRow(const Table& t, const engine::RunResult& r, Check check) {
  ASSERT_EQ(t.rows.size(), r.trajectory.size() + (r.end ? 1 : 0));
  for (size_t row = 0; row < r.trajectory.size(); ++row) {
    ASSERT_EQ(t.rows[row].size(), t.header.size());
    check(t.rows[row], r.trajectory[row]);
  }
}

scene::Scene TwoObstacles() {
  scene::Scene scene;
  scene.name = "csv";
  scene.duration = 0.5;
  scene.goal.position = {3, 0};
  for (const char* name : {"q", "q_x"}) {  // once clashed: `q_x` as q's column and as a name
    scene::ObstacleConfig o;
    o.name = name;
    o.motion = scene::FixedMotion{{1.5, name[1] ? -1.0 : 1.0}};
    scene.obstacles.push_back(o);
  }
  return scene;
}

TEST(TrajectoryCsv, ColumnNamesAreUniqueAndNamedOnce) {
  const scene::Scene scene = TwoObstacles();
  const engine::RunResult r = engine::RunScene(scene);
  const std::string csv = TrajectoryCsv(scene, r);
  const std::vector<std::string> header = Split(csv.substr(0, csv.find('\n')));
  EXPECT_EQ(std::set<std::string>(header.begin(), header.end()).size(), header.size());
  for (const char* column : {"clearance", "obstacle.q.x", "obstacle.q.y", "obstacle.q.clearance",
                             "obstacle.q_x.x", "obstacle.q_x.clearance", "q_x"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  }
  EXPECT_EQ(ObstacleColumn("a.b", "x"), "obstacle.a.b.x");
}

TEST(TrajectoryCsv, ClearanceColumnsHoldTheLeastAndEachObstaclesClearance) {
  const scene::Scene scene = TwoObstacles();
  const engine::RunResult r = engine::RunScene(scene);
  const Table t = Read(TrajectoryCsv(scene, r));
  ForEachRow(t, r, [&t](const std::vector<std::string>& cells, const engine::ControlSample& s) {
    EXPECT_EQ(std::strtod(cells[t.Column("t")].c_str(), nullptr), s.time);
    const double q = std::strtod(cells[t.Column("obstacle.q.clearance")].c_str(), nullptr);
    const double qx = std::strtod(cells[t.Column("obstacle.q_x.clearance")].c_str(), nullptr);
    EXPECT_EQ(q, s.clearances[0]);
    EXPECT_EQ(qx, s.clearances[1]);
    EXPECT_EQ(std::strtod(cells[t.Column("clearance")].c_str(), nullptr), std::min(q, qx));
    EXPECT_EQ(std::strtod(cells[t.Column("x")].c_str(), nullptr), s.state[0]);  // exactly
  });
}

TEST(TrajectoryCsv, WithoutObstaclesTheClearanceCellIsEmpty) {
  scene::Scene scene;
  scene.name = "bare";
  scene.duration = 0.05;
  const engine::RunResult r = engine::RunScene(scene);
  std::stringstream in(TrajectoryCsv(scene, r));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line);
  const size_t at = static_cast<size_t>(std::find(header.begin(), header.end(), "clearance") - header.begin());
  ASSERT_LT(at, header.size());
  std::getline(in, line);
  EXPECT_EQ(Split(line)[at], "");
}

// The last row is the run's end, t = duration: the state and the obstacles' cells filled,
// every input, law, filter and sensing cell empty, as many cells as the header.
TEST(TrajectoryCsv, TheLastRowIsTheEndAtTheDurationWithEmptyInputCells) {
  scene::Scene scene = TwoObstacles();
  scene.controller.safety_filter = controllers::CbfFilterConfig{};
  scene.sensing.obstacles.position_std = 0.05;
  const engine::RunResult r = engine::RunScene(scene);
  ASSERT_TRUE(r.end.has_value());
  const Table t = Read(TrajectoryCsv(scene, r));
  ASSERT_EQ(t.rows.size(), r.trajectory.size() + 1);
  const std::vector<std::string>& last = t.rows.back();
  ASSERT_EQ(last.size(), t.header.size());
  EXPECT_EQ(last[t.Column("t")], "0.5");
  EXPECT_EQ(std::strtod(last[t.Column("x")].c_str(), nullptr), r.end->state[0]);
  EXPECT_EQ(std::strtod(last[t.Column("obstacle.q_x.clearance")].c_str(), nullptr), r.end->clearances[1]);
  for (size_t c = t.Column("a_cmd"); c < t.Column("clearance"); ++c) EXPECT_EQ(last[c], "") << t.header[c];
  for (size_t c = t.Column("obstacle.q_x.clearance") + 1; c < last.size(); ++c) {
    EXPECT_EQ(last[c], "") << t.header[c];
  }
  EXPECT_NE(t.rows[t.rows.size() - 2][t.Column("a_cmd")], "");
}

TEST(TrajectoryCsv, TheSafetyFiltersColumnsComeOnlyWithAFilter) {
  scene::Scene scene = TwoObstacles();
  const std::string plain = TrajectoryCsv(scene, engine::RunScene(scene));
  EXPECT_EQ(plain.substr(0, plain.find('\n')).find("a_nom"), std::string::npos);
  scene.controller.safety_filter = controllers::CbfFilterConfig{};
  const engine::RunResult r = engine::RunScene(scene);
  const Table t = Read(TrajectoryCsv(scene, r));
  ForEachRow(t, r, [&t](const std::vector<std::string>& cells, const engine::ControlSample& s) {
    EXPECT_EQ(std::strtod(cells[t.Column("a_nom")].c_str(), nullptr), s.nominal[0]);
    EXPECT_EQ(std::strtod(cells[t.Column("cbf_min_barrier")].c_str(), nullptr), s.filter.min_barrier);
    EXPECT_EQ(cells[t.Column("cbf_rows")], std::to_string(s.filter.obstacle_rows));
    EXPECT_EQ(cells[t.Column("cbf_failed")], "0");
  });
}

// Measured values beside the true ones, only with a sensing block; an obstacle not shown
// (here: out of range, the second one) has empty cells, never NaN.
TEST(TrajectoryCsv, TheMeasuredColumnsComeOnlyWithSensingAndAreEmptyWhenNothingIsShown) {
  scene::Scene scene = TwoObstacles();
  const std::string plain = TrajectoryCsv(scene, engine::RunScene(scene));
  EXPECT_EQ(plain.find("_meas"), std::string::npos);
  scene.obstacles[1].motion = scene::FixedMotion{{9, -1}};
  scene.sensing.obstacles.range = 5.0;
  scene.sensing.obstacles.position_std = 0.1;
  scene.sensing.state.noise_std.setConstant(0.01);
  const engine::RunResult r = engine::RunScene(scene);
  const std::string csv = TrajectoryCsv(scene, r);
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  const Table t = Read(csv);
  ForEachRow(t, r, [&t](const std::vector<std::string>& cells, const engine::ControlSample& s) {
    ASSERT_TRUE(s.sensing);
    EXPECT_EQ(std::strtod(cells[t.Column("theta_meas")].c_str(), nullptr), s.sensing->state[2]);
    EXPECT_EQ(std::strtod(cells[t.Column("obstacle.q.x_meas")].c_str(), nullptr), s.sensing->obstacles[0].centre.x());
    EXPECT_EQ(cells[t.Column("obstacle.q.meas_fresh")], "1");
    for (const char* field : {"x_meas", "y_meas", "vx_meas", "vy_meas", "meas_age", "meas_fresh"}) {
      EXPECT_EQ(cells[t.Column(ObstacleColumn("q_x", field))], "") << field;
    }
  });
}

}  // namespace
}  // namespace testbed::outputs
