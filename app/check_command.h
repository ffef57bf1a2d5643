// `testbed check`: scenes run against their `expect:` blocks, PASS, FAIL (one line per
// expectation that did not hold) or SKIP per scene; with --out each run's outputs (no
// plots) in DIR/<scene name>. Every scene is loaded, and every directory claimed, before
// any runs.
#pragma once

#include <string>
#include <vector>

#include "app/scene_options.h"

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

struct CheckArgs {
  std::vector<std::string> scenes;  // the scene files
  std::string out;                  // --out; "": nothing written
  Overrides overrides;              // --set, --unset, applied to every scene
  bool progress = false;            // --progress
};

// Adds `check` and its options to `app`; returns the command.
CLI::App* AddCheckCommand(CLI::App* app, CheckArgs* args);

// Exit code 1 when an expectation did not hold. Two scenes of one name with --out are bad
// input, placed at the second one's name.
int RunCheckCommand(const CheckArgs& args);

}  // namespace testbed::app
