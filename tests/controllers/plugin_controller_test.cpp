// A law from a shared library: every field of the observation crosses as it is (the test
// plug-in echoes them as step values), its declared columns come back named "plugin.NAME",
// its run values are what its last call left, a non-finite state never reaches it, and
// every way of loading or calling it wrongly is an error naming the key and saying why.
#include "controllers/plugin_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "config/config_issue.h"
#include "config/node.h"

namespace testbed::controllers {
namespace {

ControllerConfig Plugin(const std::string& library, const std::string& marker = "") {
  ControllerConfig c;
  PluginConfig p;
  p.library = library;
  if (!marker.empty()) p.params.entries.push_back({marker, {}, config::Node::Scalar("true", false, {})});
  c.law = p;
  return c;
}

Observation Shown() {
  Observation obs;
  obs.time = 0.25;
  obs.state << 1.5, -0.5, 0.3, 0.8, 0.1;
  obs.goal = {6.0, 1.0};
  obs.goal_tolerance = 0.2;
  obs.limits = {4.0, 3.0, 2.0, 0.5};
  obs.control_period = 0.02;
  obs.robot.wheelbase = 0.6;
  obs.robot.body_length = 0.9;
  ObstacleObservation ob;
  ob.centre = {3.0, 0.5};
  ob.velocity = {0.1, -0.4};
  ob.footprint.kind = ObstacleFootprint::Kind::kBox;
  ob.footprint.half_extents = {0.3, 0.4};
  ob.seen = false;
  ob.age = 0.06;
  obs.obstacles = {ob, ob};
  return obs;
}

// The ConfigError's key and message, or a failure.
config::ConfigIssue LoadError(const ControllerConfig& c) {
  try {
    PluginController p(c, 0.5);
  } catch (const config::ConfigError& e) {
    return e.issue();
  }
  ADD_FAILURE() << "expected a config::ConfigError";
  return {{"none"}, ""};
}

TEST(PluginController, EveryObservationFieldCrossesAsItIs) {
  const PluginController law(Plugin(TESTBED_TEST_PLUGIN_OK), 0.5);
  ASSERT_EQ(law.Diagnostics().step.size(), 18u);
  EXPECT_EQ(law.Diagnostics().step[0].name, "plugin.time");
  ASSERT_EQ(law.Diagnostics().run.size(), 1u);
  EXPECT_EQ(law.Diagnostics().run[0].name, "plugin.calls");
  const std::unique_ptr<ControllerState> state = law.MakeState();
  const Observation obs = Shown();
  const ControlOutput out = law.Compute(obs, state.get());
  EXPECT_EQ(out.u, InputVector(0.5, 0.1));
  const std::vector<double> expected = {0.25, 1.5, 0.3, 6.0, 0.2, 4.0, 3.0, 2.0, 0.5, 0.02, 0.6, 0.9,
                                        2.0, 3.0, -0.4, std::hypot(0.3, 0.4), 0.0, 0.06};
  EXPECT_EQ(out.step_values, expected);
  EXPECT_EQ(law.RunValues(*state), std::vector<double>{1.0});
  law.Compute(obs, state.get());
  EXPECT_EQ(law.RunValues(*state), std::vector<double>{2.0});
  EXPECT_EQ(law.library(), TESTBED_TEST_PLUGIN_OK);
  EXPECT_EQ(law.library_sha256().size(), 64u);
}

TEST(PluginController, EachRunHasItsOwnInstance) {
  const PluginController law(Plugin(TESTBED_TEST_PLUGIN_OK), 0.5);
  const std::unique_ptr<ControllerState> a = law.MakeState(), b = law.MakeState();
  law.Compute(Shown(), a.get());
  law.Compute(Shown(), a.get());
  law.Compute(Shown(), b.get());
  EXPECT_EQ(law.RunValues(*a), std::vector<double>{2.0});
  EXPECT_EQ(law.RunValues(*b), std::vector<double>{1.0});
}

TEST(PluginController, ANonFiniteStateNeverReachesThePlugin) {
  const PluginController law(Plugin(TESTBED_TEST_PLUGIN_OK), 0.5);
  const std::unique_ptr<ControllerState> state = law.MakeState();
  Observation obs = Shown();
  obs.state[kY] = NAN;
  const ControlOutput out = law.Compute(obs, state.get());
  EXPECT_EQ(out.u, InputVector::Zero());
  ASSERT_EQ(out.step_values.size(), 18u);
  EXPECT_TRUE(std::isnan(out.step_values[0]));
  EXPECT_EQ(law.RunValues(*state), std::vector<double>{0.0});  // not called
}

TEST(PluginController, AComputeErrorOrANonFiniteInputFailsTheStepWithItsMessage) {
  const PluginController failing(Plugin(TESTBED_TEST_PLUGIN_OK, "fail"), 0.5);
  const std::unique_ptr<ControllerState> state = failing.MakeState();
  Observation obs = Shown();
  failing.Compute(obs, state.get());  // t = 0.25 s: fine
  obs.time = 0.5;
  try {
    failing.Compute(obs, state.get());
    FAIL() << "expected a LawError";
  } catch (const LawError& e) {
    EXPECT_NE(std::string(e.what()).find("failed at t = 0.5 s: deliberate failure at 0.50 s"), std::string::npos)
        << e.what();
  }
  const PluginController nan(Plugin(TESTBED_TEST_PLUGIN_OK, "nan"), 0.5);
  const std::unique_ptr<ControllerState> s2 = nan.MakeState();
  try {
    nan.Compute(Shown(), s2.get());
    FAIL() << "expected a LawError";
  } catch (const LawError& e) {
    EXPECT_NE(std::string(e.what()).find("returned a non-finite input at t = 0.25 s (a = nan, omega = 0.1)"),
              std::string::npos)
        << e.what();
  }
}

TEST(PluginController, LoadErrorsNameTheKeyAndSayWhy) {
  config::ConfigIssue e = LoadError(Plugin(TESTBED_TEST_PLUGIN_NOENTRY));
  EXPECT_EQ(e.key(), "library");
  EXPECT_NE(e.message.find("exports no testbed_controller_plugin() (is it a testbed plug-in?)"), std::string::npos)
      << e.message;
  e = LoadError(Plugin(TESTBED_TEST_PLUGIN_ABI2));
  EXPECT_EQ(e.key(), "library");
  EXPECT_NE(e.message.find("built for plug-in ABI 2.0; this testbed loads ABI 1.x"), std::string::npos) << e.message;
  e = LoadError(Plugin(TESTBED_TEST_PLUGIN_INCOMPLETE));
  EXPECT_EQ(e.key(), "library");
  EXPECT_NE(e.message.find("create, compute and destroy are all needed"), std::string::npos) << e.message;
  e = LoadError(Plugin(TESTBED_TEST_PLUGIN_OK, "reject"));
  EXPECT_EQ(e.key(), "params");
  EXPECT_NE(e.message.find("the plug-in refused them: params rejected: {\"reject\":true}"), std::string::npos)
      << e.message;
  e = LoadError(Plugin(TESTBED_TEST_PLUGIN_OK, "bad_name"));
  EXPECT_EQ(e.key(), "params");
  EXPECT_NE(e.message.find("declares step column 'Bad-Name': only a-z, 0-9 and '_' may be in a name"),
            std::string::npos)
      << e.message;

  const std::filesystem::path text = std::filesystem::temp_directory_path() / "testbed-not-a-library.so";
  std::ofstream(text) << "not an ELF file\n";
  e = LoadError(Plugin(text.string()));
  EXPECT_EQ(e.key(), "library");
  EXPECT_NE(e.message.find("cannot load it: "), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("testbed-not-a-library.so"), std::string::npos) << e.message;  // dlerror's text
  std::filesystem::remove(text);

  ControllerConfig pinned = Plugin(TESTBED_TEST_PLUGIN_OK);
  std::get<PluginConfig>(pinned.law).library_sha256 = std::string(64, '0');
  e = LoadError(pinned);
  EXPECT_EQ(e.key(), "library_sha256");
  EXPECT_NE(e.message.find("has changed since the scene was written"), std::string::npos) << e.message;
}

TEST(ParamsJson, ScalarsAreTypedAsYamlReadsThem) {
  config::Node p = config::Node::Map({});
  const auto add = [&p](const std::string& key, config::Node v) { p.entries.push_back({key, {}, std::move(v)}); };
  add("int", config::Node::Scalar("42", false, {}));
  add("real", config::Node::Scalar("1.5e-3", false, {}));
  add("flag", config::Node::Scalar("false", false, {}));
  add("quoted", config::Node::Scalar("42", true, {}));
  add("word", config::Node::Scalar("fast", false, {}));
  add("none", config::Node{});
  config::Node list = config::Node::Sequence({});
  list.items.push_back(config::Node::Scalar("1", false, {}));
  list.items.push_back(config::Node::Scalar("x", false, {}));
  add("list", list);
  EXPECT_EQ(ParamsJson(p),
            R"({"int":42,"real":0.0015,"flag":false,"quoted":"42","word":"fast","none":null,"list":[1,"x"]})");
}

TEST(PluginNameProblem, OnlyShortLowerCaseNamesOnce) {
  EXPECT_EQ(PluginNameProblem("braking_steps2", {}), "");
  EXPECT_NE(PluginNameProblem("", {}), "");
  EXPECT_NE(PluginNameProblem(std::string(65, 'a'), {}), "");
  EXPECT_NE(PluginNameProblem("plugin.x", {}), "");
  EXPECT_EQ(PluginNameProblem("ttc", {"ttc"}), "declared twice");
}

}  // namespace
}  // namespace testbed::controllers
