#include "app/progress_option.h"

#include <CLI/CLI.hpp>

namespace testbed::app {

void AddProgressOption(CLI::App* command, bool* forced) {
  command->add_flag("--progress", *forced,
                    "Show progress (simulated time, rate, time left) even when stderr is not a terminal; "
                    "on a terminal it shows by itself for work longer than half a second");
}

ProgressBar::Mode ProgressMode(bool quiet, bool forced) {
  if (quiet) return ProgressBar::Mode::kOff;
  return forced ? ProgressBar::Mode::kForced : ProgressBar::Mode::kAuto;
}

}  // namespace testbed::app
