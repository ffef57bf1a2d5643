// A --set value without '=': the message names the option as given and shows the
// KEY=VALUE it probably meant.
#include "app/scene_options.h"

#include <gtest/gtest.h>

#include <string>

namespace testbed::app {
namespace {

TEST(MissingEqualsMessage, PutsTheEqualsSignWhereTheBlankWas) {
  EXPECT_EQ(MissingEqualsMessage("controller.cost ppf"),
            "--set 'controller.cost ppf': expected KEY=VALUE (e.g. --set controller.cost=ppf)");
  EXPECT_EQ(MissingEqualsMessage("controller  {type: lqr}"),
            "--set 'controller  {type: lqr}': expected KEY=VALUE (e.g. --set 'controller={type: lqr}')");
}

TEST(MissingEqualsMessage, AKeyAloneGetsAPlaceholderValue) {
  EXPECT_EQ(MissingEqualsMessage("controller.cost"),
            "--set 'controller.cost': expected KEY=VALUE (e.g. --set controller.cost=VALUE)");
  EXPECT_EQ(MissingEqualsMessage(""), "--set '': expected KEY=VALUE (e.g. --set controller.cost=ppf)");
}

TEST(MissingEqualsMessage, IsEmptyWithAnEqualsSign) {
  EXPECT_EQ(MissingEqualsMessage("controller.cost=ppf"), "");
  EXPECT_EQ(MissingEqualsMessage("description="), "");
}

}  // namespace
}  // namespace testbed::app
