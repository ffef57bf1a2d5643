// The safety filter block's one set of rules (ValidateSafetyFilter): the declared bounds
// and the limit rows' gain against the control period, keys relative to `safety_filter`.
#include "controllers/safety_filter_config.h"

#include <gtest/gtest.h>

namespace testbed::controllers {
namespace {

std::string KeyOf(const config::MaybeIssue& issue) { return issue ? issue->key() : "(none)"; }

TEST(ValidateSafetyFilter, DefaultsAndNoneAreValid) {
  EXPECT_FALSE(ValidateSafetyFilter(NoFilter{}, 0.01));
  EXPECT_FALSE(ValidateSafetyFilter(CbfFilterConfig{}, 0.01));
  EXPECT_EQ(FilterName(SafetyFilterConfig{}), "none");
  EXPECT_EQ(FilterName(CbfFilterConfig{}), "cbf");
}

TEST(ValidateSafetyFilter, EachBoundNamesItsKey) {
  CbfFilterConfig c;
  c.gains[1] = 0.0;
  EXPECT_EQ(KeyOf(ValidateSafetyFilter(c, 0.01)), "gains[1]");
  c = CbfFilterConfig{};
  c.range = 0.0;
  EXPECT_EQ(KeyOf(ValidateSafetyFilter(c, 0.01)), "range");
  c = CbfFilterConfig{};
  c.obstacle_accel_bound = -0.1;
  EXPECT_EQ(KeyOf(ValidateSafetyFilter(c, 0.01)), "obstacle_accel_bound");
  c = CbfFilterConfig{};
  c.obstacle_accel_bound = 0.0;  // exact for fixed and constant-velocity obstacles
  EXPECT_FALSE(ValidateSafetyFilter(c, 0.01));
  c.slack_weight = 0.0;
  EXPECT_EQ(KeyOf(ValidateSafetyFilter(c, 0.01)), "slack_weight");
}

TEST(ValidateSafetyFilter, LimitGainAtMostOneOverThePeriod) {
  CbfFilterConfig c;
  c.limit_gain = 100.0;
  EXPECT_FALSE(ValidateSafetyFilter(c, 0.01));  // k·T = 1: still exact
  const config::MaybeIssue issue = ValidateSafetyFilter(c, 0.02);
  EXPECT_EQ(KeyOf(issue), "limit_gain");
  EXPECT_NE(issue->message.find("limit_gain · control_period = 2 exceeds 1"), std::string::npos) << issue->message;
}

}  // namespace
}  // namespace testbed::controllers
