#include "sweep/results_table.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace testbed::sweep {
namespace {

TEST(CsvLine, QuotesWhatNeedsItAndReadsBack) {
  const std::vector<std::string> cells = {"1", "[0.3, 0.7, 0.5]", "say \"hi\"", "", "two\nlines"};
  const std::string line = CsvLine(cells);
  EXPECT_EQ(line, "1,\"[0.3, 0.7, 0.5]\",\"say \"\"hi\"\"\",,\"two lines\"\n");
  std::vector<std::string> back = cells;
  back[4] = "two lines";  // a row is one line
  EXPECT_EQ(*ParseCsvLine(std::string_view(line).substr(0, line.size() - 1)), back);
  EXPECT_FALSE(ParseCsvLine("\"open"));
  EXPECT_FALSE(ParseCsvLine("\"a\"b"));
}

TEST(Outcome, FollowsItsPrecedence) {
  engine::RunMetrics m;
  m.reach_time = 2.0;
  EXPECT_EQ(OutcomeOf(m), Outcome::kSuccess);
  m.reach_time.reset();
  EXPECT_EQ(OutcomeOf(m), Outcome::kNotReached);
  m.collision = true;
  EXPECT_EQ(OutcomeOf(m), Outcome::kCollision);
  m.reach_time = 2.0;  // reached after touching: still a collision
  EXPECT_EQ(OutcomeOf(m), Outcome::kCollision);
  m.numerical_failure = "non-finite state";
  EXPECT_EQ(OutcomeOf(m), Outcome::kNumericalFailure);
  for (int k = 0; k < kOutcomeCount; ++k) {
    EXPECT_EQ(OutcomeFromName(OutcomeName(static_cast<Outcome>(k))), static_cast<Outcome>(k));
  }
}

TEST(MetricCells, OnePerColumnAndEmptyWhereAbsent) {
  engine::RunMetrics m;
  m.min_clearance = INFINITY;  // no obstacles
  const std::vector<std::string> cells = MetricCells(m, {});
  ASSERT_EQ(cells.size(), MetricColumns({}).size());
  EXPECT_EQ(cells[4], "");   // min_clearance
  EXPECT_EQ(cells[6], "");   // reach_time
  EXPECT_EQ(cells[0], "false");
}

TEST(MetricCells, TheLawsRunValuesStandAfterInadmissibleStepsEmptyWhereALawHasNone) {
  engine::RunMetrics m;
  m.law_columns = {{"riccati_failures", controllers::DiagnosticColumn::Kind::kCount, {}}};
  m.law_values = {3.0};
  const std::vector<std::string> law = {"riccati_failures", "plugin.braking_steps"};
  const std::vector<std::string> names = MetricColumns(law);
  const std::vector<std::string> cells = MetricCells(m, law);
  ASSERT_EQ(cells.size(), names.size());
  const auto at = std::find(names.begin(), names.end(), "inadmissible_control_steps") - names.begin();
  EXPECT_EQ(names[static_cast<size_t>(at) + 1], "riccati_failures");
  EXPECT_EQ(names[static_cast<size_t>(at) + 2], "plugin.braking_steps");
  EXPECT_EQ(names[static_cast<size_t>(at) + 3], "control_steps");
  EXPECT_EQ(cells[static_cast<size_t>(at) + 1], "3");
  EXPECT_EQ(cells[static_cast<size_t>(at) + 2], "");
  EXPECT_EQ(LawColumnsOf(HeaderColumns({"method"}, law)), law);
  EXPECT_EQ(LawColumnsOf({"index", "method"}), std::nullopt);
}

}  // namespace
}  // namespace testbed::sweep
