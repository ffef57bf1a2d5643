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

engine::Scene TwoObstacles() {
  engine::Scene scene;
  scene.name = "csv";
  scene.duration = 0.5;
  scene.goal.position = {3, 0};
  for (const char* name : {"q", "q_x"}) {  // once clashed: `q_x` as q's column and as a name
    engine::ObstacleConfig o;
    o.name = name;
    o.motion = engine::FixedMotion{{1.5, name[1] ? -1.0 : 1.0}};
    scene.obstacles.push_back(o);
  }
  return scene;
}

TEST(TrajectoryCsv, ColumnNamesAreUniqueAndNamedOnce) {
  const engine::Scene scene = TwoObstacles();
  const engine::RunResult r = engine::RunScene(scene);
  const std::string csv = TrajectoryCsv(scene, r.trajectory);
  const std::vector<std::string> header = Split(csv.substr(0, csv.find('\n')));
  EXPECT_EQ(std::set<std::string>(header.begin(), header.end()).size(), header.size());
  for (const char* column : {"clearance", "obstacle.q.x", "obstacle.q.y", "obstacle.q.clearance",
                             "obstacle.q_x.x", "obstacle.q_x.clearance", "q_x"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  }
  EXPECT_EQ(ObstacleColumn("a.b", "x"), "obstacle.a.b.x");
}

TEST(TrajectoryCsv, ClearanceColumnsHoldTheLeastAndEachObstaclesClearance) {
  const engine::Scene scene = TwoObstacles();
  const engine::RunResult r = engine::RunScene(scene);
  std::stringstream in(TrajectoryCsv(scene, r.trajectory));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line);
  const auto column = [&header](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  size_t row = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = Split(line);
    ASSERT_EQ(cells.size(), header.size());
    const engine::ControlSample& s = r.trajectory[row++];
    EXPECT_EQ(std::strtod(cells[column("t")].c_str(), nullptr), s.time);
    const double q = std::strtod(cells[column("obstacle.q.clearance")].c_str(), nullptr);
    const double qx = std::strtod(cells[column("obstacle.q_x.clearance")].c_str(), nullptr);
    EXPECT_EQ(q, s.clearances[0]);
    EXPECT_EQ(qx, s.clearances[1]);
    EXPECT_EQ(std::strtod(cells[column("clearance")].c_str(), nullptr), std::min(q, qx));
    EXPECT_EQ(std::strtod(cells[column("x")].c_str(), nullptr), s.state[0]);  // exactly
  }
  EXPECT_EQ(row, r.trajectory.size());
}

TEST(TrajectoryCsv, WithoutObstaclesTheClearanceCellIsEmpty) {
  engine::Scene scene;
  scene.name = "bare";
  scene.duration = 0.05;
  const engine::RunResult r = engine::RunScene(scene);
  std::stringstream in(TrajectoryCsv(scene, r.trajectory));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line);
  const size_t at = static_cast<size_t>(std::find(header.begin(), header.end(), "clearance") - header.begin());
  ASSERT_LT(at, header.size());
  std::getline(in, line);
  EXPECT_EQ(Split(line)[at], "");
}

}  // namespace
}  // namespace testbed::outputs
