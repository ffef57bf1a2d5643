// `testbed run`: one scene simulated, its outputs written to one directory (scene.yaml,
// metrics.json, trajectory.csv, plots/ and, with --render, frames/ and video.mp4) and its
// summary printed.
#pragma once

#include <string>

#include "app/scene_options.h"

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

struct RunArgs {
  std::string scene;     // the scene file ("-": standard input)
  std::string out;       // --out; "": out/<scene name>
  Overrides overrides;   // --set, --unset, --plant, --no-plots, --render, in order
  bool quiet = false;
  bool progress = false;  // --progress
  std::string assets;    // --assets
};

// Adds `run` and its options to `app`; returns the command.
CLI::App* AddRunCommand(CLI::App* app, RunArgs* args);

// Exit code 1 when the run failed numerically.
int RunRunCommand(const RunArgs& args);

}  // namespace testbed::app
