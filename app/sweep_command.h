// `testbed sweep`: check, run, export, merge, summary and schema of a sweep file
// (docs/sweep-format.md), on the command line's conventions (exit 2 for bad input with
// nothing written, 1 when a run could not run, a progress bar on a terminal).
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace testbed::app {

struct SweepArgs {
  std::string sweep;               // the sweep file
  std::string out;                 // --out
  int threads = 0;                 // -j; 0: the CPUs this process may use
  std::string shard = "0/1";       // --shard K/N
  bool resume = false;
  bool no_plots = false;
  bool quiet = false;
  bool progress = false;           // --progress
  bool every_run = false;          // check's --every-run
  long long index = 0;             // export's run
  std::vector<std::string> dirs;   // merge's shards, summary's directory
};

// Adds `sweep` and its subcommands to `app`; returns the `sweep` command.
CLI::App* AddSweepCommand(CLI::App* app, SweepArgs* args);

// Runs whichever subcommand of `sweep` was given.
int RunSweepCommand(const CLI::App& sweep, const SweepArgs& args);

// The worker threads by default: SLURM_CPUS_PER_TASK when set, else the CPUs in this
// process's affinity mask.
int DefaultThreads();

}  // namespace testbed::app
