#include "sweep/sweep_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/metrics.h"
#include "sweep/results_table.h"

namespace testbed::sweep {
namespace {

// The per-limit columns, every run within every limit (0 steps, worst 0).
void WithinEveryLimit(ResultsTable* t) {
  for (int i = 0; i < engine::kLimitCount; ++i) {
    const std::string name = engine::LimitName(static_cast<engine::Limit>(i));
    t->header.push_back(LimitStepsColumn(name));
    t->header.push_back(LimitWorstColumn(name));
    for (std::vector<std::string>& row : t->rows) row.insert(row.end(), {"0", "0"});
  }
}

TEST(WilsonInterval, MatchesPublishedValues) {
  // Brown, Cai & DasGupta (2001), and the closed form: 0/10 → [0, 0.2775], 5/10 → [0.2366, 0.7634].
  auto [lo, hi] = WilsonInterval(0, 10);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 0.27753, 1e-5);
  std::tie(lo, hi) = WilsonInterval(5, 10);
  EXPECT_NEAR(lo, 0.23659, 1e-5);
  EXPECT_NEAR(hi, 0.76341, 1e-5);
  std::tie(lo, hi) = WilsonInterval(10, 10);
  EXPECT_NEAR(lo, 0.72247, 1e-5);
  EXPECT_EQ(hi, 1.0);
}

TEST(WilsonInterval, CoversTheTrueRateAboutNinetyFivePercentOfTheTime) {
  // Exact coverage for p = 0.3, n = 50 by summing the binomial over k.
  const int n = 50;
  const double p = 0.3;
  double covered = 0.0;
  for (int k = 0; k <= n; ++k) {
    const auto [lo, hi] = WilsonInterval(k, n);
    const double pk = std::exp(std::lgamma(n + 1) - std::lgamma(k + 1) - std::lgamma(n - k + 1) + k * std::log(p) +
                               (n - k) * std::log(1 - p));
    if (lo <= p && p <= hi) covered += pk;
  }
  EXPECT_GT(covered, 0.93);
  EXPECT_LT(covered, 0.98);
}

TEST(Summarize, CountsOutcomesPerMethodAndGroup) {
  SweepManifest m;
  m.name = "s";
  m.methods = {"a", "b"};
  m.groups = {"plant"};
  m.runs = 4;
  ResultsTable t;
  t.header = {"index", "method", "plant", "reach_time", "min_clearance", "admissible", "riccati_failures",
              "filter_barrier_active_steps", "filter_slack_steps", "filter_min_barrier", "filter_failures", "outcome"};
  // Method b runs a safety filter: its rows fill the filter's cells (an error row has none).
  t.rows = {{"0", "a", "kinematic", "2", "0.5", "true", "0", "", "", "", "", "success"},
            {"1", "b", "kinematic", "", "-0.1", "true", "0", "40", "3", "-0.2", "0", "collision"},
            {"2", "a", "dynamic", "3", "0.25", "false", "2", "", "", "", "", "success"},
            {"3", "b", "dynamic", "", "", "true", "0", "", "", "", "", "error"}};
  WithinEveryLimit(&t);
  const nlohmann::ordered_json s = Summarize(m, t);
  EXPECT_EQ(s["methods"][0]["method"], "a");
  EXPECT_EQ(s["methods"][0]["success_rate"], 1.0);
  EXPECT_EQ(s["methods"][0]["claim_rate"], 0.5);           // one of the two was inadmissible
  EXPECT_EQ(s["methods"][0]["riccati_failure_rate"], 0.5);
  EXPECT_EQ(s["methods"][0]["reach_time_s"]["p50"], 2.5);
  EXPECT_EQ(s["methods"][1]["collision_rate"], 0.5);
  EXPECT_EQ(s["methods"][1]["outcomes"]["error"], 1);
  EXPECT_EQ(s["methods"][1]["inadmissible_rate"], 0.0);    // errors have no metrics to count
  EXPECT_FALSE(s["methods"][0].contains("safety_filter"));
  EXPECT_EQ(s["methods"][1]["safety_filter"]["runs"], 1);
  EXPECT_EQ(s["methods"][1]["safety_filter"]["slack_rate"], 1.0);
  EXPECT_EQ(s["methods"][1]["safety_filter"]["min_barrier_m"]["p50"], -0.2);
  ASSERT_EQ(s["by_group"].size(), 4u);
  EXPECT_EQ(s["by_group"][1]["groups"]["plant"], "dynamic");
  EXPECT_EQ(s["by_group"][1]["min_clearance_m"]["p50"], 0.25);
  EXPECT_NE(SummaryText(s).find("  a plant=dynamic"), std::string::npos) << SummaryText(s);
  EXPECT_NE(SummaryText(s).find("b: safety filter needed its slack in 1 of 1 run (100.0%), unsolved QP in 0; min barrier p05 -0.2 m"),
            std::string::npos)
      << SummaryText(s);
}

// The printed counts read as English: "1 of 1 grid point meets", "1 of 2 grid points".
TEST(SummaryText, CountsAreSingularForOne) {
  SweepManifest m;
  m.name = "s";
  m.methods = {"a", "b"};
  m.grid = {"goal.y"};
  m.runs = 3;
  ResultsTable t;
  t.header = {"index", "method", "goal.y", "reach_time", "min_clearance", "admissible", "riccati_failures",
              "filter_barrier_active_steps", "filter_slack_steps", "filter_min_barrier", "filter_failures", "outcome"};
  t.rows = {{"0", "a", "0", "2", "0.5", "true", "0", "40", "3", "-0.2", "0", "success"},
            {"1", "b", "0", "2", "0.5", "true", "0", "40", "0", "0.1", "0", "success"},
            {"2", "b", "1", "", "-0.1", "true", "0", "40", "3", "-0.2", "0", "collision"}};
  WithinEveryLimit(&t);
  const std::string text = SummaryText(Summarize(m, t));
  for (const std::string line : {"\na: 1 of 1 grid point meets the claim (success, admissible); best:",
                                 "\nb: 1 of 2 grid points meets the claim (success, admissible); best:",
                                 "\na: safety filter needed its slack in 1 of 1 run (100.0%), unsolved QP in 0;",
                                 "\nb: safety filter needed its slack in 1 of 2 runs (50.0%), unsolved QP in 0;"}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << "\nin:\n" << text;
  }
  EXPECT_EQ(text.find("limits broken"), std::string::npos) << text;
}

// Per limit, the runs that broke it, their share of the runs that ran, and the median and
// largest of their worst values; a line per method that broke any.
TEST(Summarize, ReportsWhichLimitsWereBrokenAndByHowMuch) {
  SweepManifest m;
  m.name = "s";
  m.methods = {"a", "b"};
  m.runs = 4;
  ResultsTable t;
  t.header = {"index", "method", "reach_time", "min_clearance", "admissible", "filter_barrier_active_steps",
              "filter_slack_steps", "filter_min_barrier", "filter_failures", "outcome"};
  t.rows = {{"0", "a", "2", "0.5", "false", "", "", "", "", "success"},
            {"1", "a", "2", "0.5", "false", "", "", "", "", "success"},
            {"2", "a", "", "", "", "", "", "", "", "error"},
            {"3", "b", "2", "0.5", "true", "", "", "", "", "success"}};
  WithinEveryLimit(&t);
  t.rows[0][t.Column("limit_a_steps")] = "3";
  t.rows[0][t.Column("limit_a_worst")] = "7.5";
  t.rows[1][t.Column("limit_a_steps")] = "1";
  t.rows[1][t.Column("limit_a_worst")] = "5.5";
  t.rows[1][t.Column("limit_phi_steps")] = "2";
  t.rows[1][t.Column("limit_phi_worst")] = "0.61";
  const nlohmann::ordered_json s = Summarize(m, t);
  const nlohmann::ordered_json& a = s["methods"][0]["limits"];
  EXPECT_EQ(a["a"]["runs_broken"], 2);
  EXPECT_EQ(a["a"]["rate"], 1.0);  // of the 2 runs that ran
  EXPECT_EQ(a["a"]["worst_p50"], 6.5);
  EXPECT_EQ(a["a"]["worst_max"], 7.5);
  EXPECT_EQ(a["omega"]["runs_broken"], 0);
  EXPECT_TRUE(a["omega"]["worst_p50"].is_null());
  EXPECT_EQ(a["phi"]["rate"], 0.5);
  const std::string text = SummaryText(s);
  EXPECT_NE(text.find("\na: limits broken: a in 100.0% of runs (worst p50 6.5 m/s^2, max 7.5 m/s^2), "
                      "phi in 50.0% of runs (worst p50 0.61 rad, max 0.61 rad)\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(text.find("\nb: limits broken"), std::string::npos) << text;
}

}  // namespace
}  // namespace testbed::sweep
