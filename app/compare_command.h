// `testbed compare`: one scene run on the kinematic and on the dynamic plant, both runs
// written (rendered too with --render) with comparison.json and their overlaid plots, and
// the two side by side printed.
#pragma once

#include <string>

#include "app/scene_options.h"

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

struct CompareArgs {
  std::string scene;      // the scene file
  std::string out;        // --out; "": out/<scene name>-compare
  Overrides overrides;    // --set, --unset, --no-plots, --render, in order
  bool quiet = false;
  bool progress = false;  // --progress
  std::string assets;     // --assets
};

// Adds `compare` and its options to `app`; returns the command.
CLI::App* AddCompareCommand(CLI::App* app, CompareArgs* args);

// Exit code 1 when either run failed numerically.
int RunCompareCommand(const CompareArgs& args);

}  // namespace testbed::app
