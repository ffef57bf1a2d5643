// The controller block's one set of rules (ValidateController): declared bounds per law
// and cost, α keeping the SDC pair controllable, and LQR's stabilising solution; keys
// name the offending value relative to `controller`.
#include "controllers/controller_config.h"

#include <gtest/gtest.h>

namespace testbed::controllers {
namespace {

constexpr double kWheelbase = 0.5;

std::string KeyOf(const config::MaybeIssue& issue) { return issue ? issue->key() : "(none)"; }

TEST(ControllerConfig, DefaultsAreValidForBothLaws) {
  EXPECT_FALSE(ValidateController(ControllerConfig{}, kWheelbase));
  ControllerConfig lqr;
  lqr.law = LqrConfig{};
  EXPECT_FALSE(ValidateController(lqr, kWheelbase));
}

TEST(ControllerConfig, WeightsAndThresholdsRespectTheirBounds) {
  ControllerConfig c;
  WeightsOf(&c.law)->q_base[2] = -1;
  EXPECT_EQ(KeyOf(ValidateController(c, kWheelbase)), "Q[2]");
  c = {};
  WeightsOf(&c.law)->r_diag[0] = 0;
  const config::MaybeIssue r = ValidateController(c, kWheelbase);
  EXPECT_EQ(KeyOf(r), "R[0]");
  EXPECT_NE(r->message.find("R must be positive definite"), std::string::npos) << r->message;
  c = {};
  WeightsOf(&c.law)->riccati.max_newton_iterations = 0;
  EXPECT_EQ(KeyOf(ValidateController(c, kWheelbase)), "riccati.max_newton_iterations");
  c = {};
  std::get<SdreConfig>(c.law).v_floor = 0;
  EXPECT_EQ(KeyOf(ValidateController(c, kWheelbase)), "v_floor");
}

TEST(ControllerConfig, CostConstantsAreCheckedUnderApf) {
  ControllerConfig c;
  std::get<SdreConfig>(c.law).cost = Mohammadi2016Cost{1000.0, 0.0};
  const config::MaybeIssue issue = ValidateController(c, kWheelbase);
  EXPECT_EQ(KeyOf(issue), "apf.r_ob");
  EXPECT_NE(issue->message.find("it divides by r_ob + d"), std::string::npos) << issue->message;
  // ppf's r_ob is another constant (m², added to s·d²): zero is allowed there.
  std::get<SdreConfig>(c.law).cost = PpfCost{1.0, 1.0, 0.0};
  EXPECT_FALSE(ValidateController(c, kWheelbase));
  std::get<SdreConfig>(c.law).cost = Rostami2018Cost{5.0, 0.0, 0.1};
  EXPECT_EQ(KeyOf(ValidateController(c, kWheelbase)), "apf.z");
}

TEST(ControllerConfig, AlphaMustKeepTheSdcPairControllable) {
  ControllerConfig c;
  std::get<SdreConfig>(c.law).alpha = {0.5, 0.5, 0.5};
  EXPECT_EQ(KeyOf(ValidateController(c, kWheelbase)), "alpha");
  std::get<SdreConfig>(c.law).alpha = {0.3, 0.7, 0.0};
  EXPECT_EQ(KeyOf(ValidateController(c, kWheelbase)), "alpha[2]");
}

TEST(ControllerConfig, LqrNeedsAStabilisingSolutionAtItsWorkingPoint) {
  ControllerConfig c;
  c.law = LqrConfig{{0.7, 0.0, 0.0}};
  const config::MaybeIssue issue = ValidateController(c, kWheelbase);
  ASSERT_TRUE(issue);
  EXPECT_EQ(issue->keys, (std::vector<std::string>{"working_point", "type"}));
  c.law = LqrConfig{{0.7, 1.42, 1.6}};
  EXPECT_EQ(KeyOf(ValidateController(c, kWheelbase)), "working_point.phi");
}

TEST(ControllerConfig, NamesComeFromTheAlternatives) {
  ControllerConfig c;
  EXPECT_EQ(LawName(c.law), "sdre");
  EXPECT_EQ(CostNameOf(c), "ppf");
  c.law = LqrConfig{};
  EXPECT_EQ(LawName(c.law), "lqr");
  EXPECT_FALSE(CostNameOf(c).has_value());
}

}  // namespace
}  // namespace testbed::controllers
