// The expectations of `check`: one readable line per failed expectation, none when all
// hold, on a run's metrics as they are.
#include "outputs/expectations.h"

#include <gtest/gtest.h>

#include "engine/simulation.h"

namespace testbed::outputs {
namespace {

using scene::ExpectConfig;
using engine::RunMetrics;

TEST(Expectations, EachFailureIsOneReadableLine) {
  RunMetrics m;
  m.collision = true;
  m.collisions.push_back({2.5, "parked", engine::PlantContact{}});
  m.final_error = 1.25;
  m.min_clearance = -0.1;
  ExpectConfig e;
  e.collision = false;
  e.reach_within = 6.0;
  e.min_clearance_above = 0.2;
  const auto failures = CheckExpectations(e, m);
  ASSERT_EQ(failures.size(), 3u);
  EXPECT_EQ(failures[0], "expected collision: false, got collided with 'parked' at t=2.5 s");
  EXPECT_EQ(failures[1], "expected reach_within: 6 s, got goal never reached (final_error 1.25 m)");
  EXPECT_NE(failures[2].find("expected min_clearance_above: 0.2 m, got -0.1 m"), std::string::npos);
  EXPECT_TRUE(CheckExpectations(ExpectConfig{}, RunMetrics{}).empty());
}

TEST(Expectations, FilterSlackSaysHowMuchWasNeeded) {
  RunMetrics m;
  m.filter.emplace();
  m.filter->slack_steps = 12;
  m.filter->max_slack = 2.5;
  ExpectConfig e;
  e.filter_slack = false;
  const auto failures = CheckExpectations(e, m);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_EQ(failures[0], "expected filter_slack: false, got 12 control steps with slack (largest 2.5 m/s^2)");
  e.filter_slack = true;
  EXPECT_TRUE(CheckExpectations(e, m).empty());
  m.filter->failures = 2;  // unsolved steps prove nothing about the filter: always a failure
  ASSERT_EQ(CheckExpectations(e, m).size(), 1u);
  EXPECT_EQ(CheckExpectations(e, m)[0], "safety filter could not solve 2 control steps (see metrics.json)");
}

TEST(Expectations, AnInadmissibleRunFailsAdmissibleTrue) {
  scene::Scene scene;
  scene.name = "t";
  scene.duration = 2.0;
  scene.goal.position = {6, 0};
  scene.robot.max_accel = 0.01;  // far below what the controller commands
  const engine::RunResult r = engine::RunScene(scene);
  ExpectConfig expect;
  expect.admissible = true;
  const auto failures = CheckExpectations(expect, r.metrics);
  ASSERT_EQ(failures.size(), 1u);
  EXPECT_NE(failures[0].find("expected admissible: true, got false"), std::string::npos);
  // Which limit, how often, how far and since when.
  const std::string steps = std::to_string(r.metrics.inadmissible_control_steps) + " of " +
                            std::to_string(r.metrics.control_steps) + " control steps";
  EXPECT_NE(failures[0].find(steps), std::string::npos) << failures[0];
  EXPECT_NE(failures[0].find("; a: "), std::string::npos) << failures[0];
  EXPECT_NE(failures[0].find("m/s^2 (limit 0.01), first at t="), std::string::npos) << failures[0];
  EXPECT_EQ(failures[0].find("omega:"), std::string::npos) << failures[0];
}

}  // namespace
}  // namespace testbed::outputs
