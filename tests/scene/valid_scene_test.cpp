// A ValidScene holds a scene whose every rule holds: made from a scene built in code by
// the same check the loader runs, and only that way (or by the loader itself).
#include "scene/valid_scene.h"

#include <gtest/gtest.h>

#include <string>

#include "config/config_issue.h"
#include "scene/scene_loader.h"

namespace testbed::scene {
namespace {

Scene Reachable() {
  Scene s;
  s.name = "t";
  s.goal.position = {1, 1};
  return s;
}

std::string Rejection(Scene s, std::string_view context = "ValidScene") {
  try {
    const ValidScene valid(std::move(s), context);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(ValidScene, ChecksASceneBuiltInCodeWithTheLoadersRules) {
  EXPECT_EQ(Rejection(Reachable()), "accepted");
  Scene s = Reachable();
  s.control_period = 0.0105;
  EXPECT_EQ(Rejection(s, "RunScene").rfind("RunScene: control_period: ", 0), 0u) << Rejection(s, "RunScene");
  // The loader blames the same rule, at its place in the document.
  try {
    LoadSceneFromString("name: t\nstart: {x: 0, y: 0}\ngoal: {x: 1, y: 1}\ncontrol_period: 0.0105\n", "t.yaml");
    ADD_FAILURE() << "loaded";
  } catch (const config::SceneError& e) {
    EXPECT_EQ(e.key(), "control_period");
    EXPECT_EQ(e.line(), 4);
  }
  s = Reachable();
  s.obstacles.resize(2);
  s.obstacles[0].name = s.obstacles[1].name = "twin";
  EXPECT_NE(Rejection(s).find("twin"), std::string::npos) << Rejection(s);
}

TEST(ValidScene, HoldsTheSceneItWasGiven) {
  Scene s = Reachable();
  s.duration = 3.5;
  const ValidScene valid(s);
  EXPECT_EQ(valid->duration, 3.5);
  EXPECT_EQ(valid.get().name, "t");
  const Scene& as_scene = valid;
  EXPECT_EQ(&as_scene, &*valid);
}

TEST(ValidScene, ASeedIsCheckedByTheSeedsRuleAndARefusedOneChangesNothing) {
  ValidScene valid(Reachable());
  valid.SetSeed(42);
  EXPECT_EQ(valid->seed, 42);
  try {
    valid.SetSeed(-1);
    ADD_FAILURE() << "accepted a negative seed";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("seed"), std::string::npos) << e.what();
  }
  EXPECT_EQ(valid->seed, 42);
}

}  // namespace
}  // namespace testbed::scene
