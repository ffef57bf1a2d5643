// `testbed overlay`: the figures of several runs on one set of axes. Each RUN_DIR is what
// `run` (or one plant of `compare`) wrote; obstacles, start and goal are the first run's,
// and each run is labelled by its scene's name.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

struct OverlayArgs {
  std::vector<std::string> runs;  // the run directories
  std::string out;                // --out; "": out/overlay-<first scene name>
  bool quiet = false;
};

// Adds `overlay` and its options to `app`; returns the command.
CLI::App* AddOverlayCommand(CLI::App* app, OverlayArgs* args);

int RunOverlayCommand(const OverlayArgs& args);

}  // namespace testbed::app
