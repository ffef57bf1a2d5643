// The kinematic-vs-dynamic comparison on hand-made runs with known deviations.
#include "outputs/plant_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace testbed::outputs {
namespace {

using engine::ControlSample;
using engine::RunResult;
using scene::Scene;

// A run along the x axis: sample i at t = 0.01·i, x = i·dx, y = y0, θ = th.
RunResult Line(int n, double dx, double y0, double th) {
  RunResult r;
  for (int i = 0; i < n; ++i) {
    ControlSample s;
    s.time = 0.01 * i;
    s.state << i * dx, y0, th, 0, 0;
    r.trajectory.push_back(s);
  }
  r.metrics.path_length = (n - 1) * dx;
  return r;
}

TEST(PlantComparison, IdenticalRunsDoNotDeviate) {
  const RunResult a = Line(50, 0.01, 0, 0.2);
  const PlantComparison c = ComparePlants(a, a);
  EXPECT_EQ(c.samples, 50);
  EXPECT_EQ(c.max_position_deviation, 0.0);
  EXPECT_EQ(c.rms_heading_deviation, 0.0);
  EXPECT_EQ(c.path_length_difference, 0.0);
}

TEST(PlantComparison, ConstantOffsetGivesEqualMaxAndRms) {
  const PlantComparison c = ComparePlants(Line(40, 0.01, 0, 0.1), Line(40, 0.01, 0.3, -0.2));
  EXPECT_NEAR(c.max_position_deviation, 0.3, 1e-12);
  EXPECT_NEAR(c.rms_position_deviation, 0.3, 1e-12);
  EXPECT_NEAR(c.max_heading_deviation, 0.3, 1e-12);
}

TEST(PlantComparison, HeadingDeviationIsWrapped) {
  const PlantComparison c =
      ComparePlants(Line(5, 0.01, 0, std::numbers::pi - 0.05), Line(5, 0.01, 0, -std::numbers::pi + 0.05));
  EXPECT_NEAR(c.max_heading_deviation, 0.1, 1e-12);
}

TEST(PlantComparison, GrowingDeviationHasItsMaxAtTheEnd) {
  // Dynamic run drifts: x scaled by 1.1, so deviation 0.1·x grows linearly.
  const PlantComparison c = ComparePlants(Line(11, 0.1, 0, 0), Line(11, 0.11, 0, 0));
  EXPECT_NEAR(c.max_position_deviation, 0.1, 1e-12);
  EXPECT_NEAR(c.max_position_deviation_time, 0.1, 1e-12);
  // RMS of 0.01·i for i = 0..10: sqrt(Σ i² / 11)·0.01 = sqrt(35)·0.01.
  EXPECT_NEAR(c.rms_position_deviation, std::sqrt(35.0) * 0.01, 1e-12);
  EXPECT_NEAR(c.path_length_difference, 0.1, 1e-12);
}

TEST(PlantComparison, ReachTimeDifferenceOnlyWhenBothReach) {
  RunResult k = Line(3, 0.1, 0, 0), d = Line(3, 0.1, 0, 0);
  k.metrics.reach_time = 2.0;
  EXPECT_FALSE(ComparePlants(k, d).reach_time_difference.has_value());
  d.metrics.reach_time = 2.5;
  EXPECT_NEAR(*ComparePlants(k, d).reach_time_difference, 0.5, 1e-12);
}

TEST(PlantComparison, ShorterRunLimitsTheSamplesAndMismatchedTimesThrow) {
  EXPECT_EQ(ComparePlants(Line(10, 0.1, 0, 0), Line(4, 0.1, 0, 0)).samples, 4);
  RunResult d = Line(4, 0.1, 0, 0);
  d.trajectory[2].time += 0.005;
  try {
    ComparePlants(Line(4, 0.1, 0, 0), d);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ComparePlants: sample 2"), std::string::npos) << e.what();
  }
}

TEST(PlantComparison, JsonNamesTheSceneAndBothOutcomes) {
  Scene scene;
  scene.name = "s";
  RunResult k = Line(3, 0.1, 0, 0), d = Line(3, 0.1, 0, 0);
  d.metrics.collision = true;
  const auto j = ComparisonJson(scene, ComparePlants(k, d));
  EXPECT_EQ(j["scene"], "s");
  EXPECT_EQ(j["collision_outcome"]["kinematic"], false);
  EXPECT_EQ(j["collision_outcome"]["dynamic"], true);
  EXPECT_EQ(j["collision_outcome"]["same"], false);
  EXPECT_TRUE(j["reach_time_difference"].is_null());
}

}  // namespace
}  // namespace testbed::outputs
