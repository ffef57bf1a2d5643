// --progress, shared by the commands that simulate, and the progress mode it and --quiet
// give: forced with --progress, off with --quiet, else on a terminal only.
#pragma once

#include "app/progress_bar.h"

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

void AddProgressOption(CLI::App* command, bool* forced);

ProgressBar::Mode ProgressMode(bool quiet, bool forced);

}  // namespace testbed::app
