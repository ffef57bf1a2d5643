#include "app/sweep_command.h"

#include <sched.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/exit_code.h"
#include "app/progress_bar.h"
#include "common/atomic_file.h"
#include "common/directory_lock.h"
#include "common/plural.h"
#include "config/config_issue.h"
#include "config/schema_docs.h"
#include "sweep/results_check.h"
#include "sweep/sweep_loader.h"
#include "sweep/sweep_merge.h"
#include "sweep/summary_files.h"
#include "sweep/sweep_plots.h"
#include "sweep/sweep_runner.h"
#include "sweep/sweep_settings.h"
#include "sweep/sweep_summary.h"

namespace testbed::app {
namespace {

namespace fs = std::filesystem;
using common::Counted;
using sweep::SweepDefinition;

// summary.json, the printed table and (unless --no-plots) the figures of the results
// directory `dir`, named `shown` in what is printed (a merge writes into its staging).
int Summarize(const sweep::SweepManifest& manifest, const fs::path& dir, const SweepArgs& args,
              const fs::path& shown) {
  const nlohmann::ordered_json summary = sweep::WriteSummaryFiles(manifest, dir, !args.no_plots);
  if (!args.quiet) {
    std::printf("%s", sweep::SummaryText(summary).c_str());
    std::printf("  results         %s/{%s,%s,%s,%s}%s\n", shown.string().c_str(), sweep::kResultsName,
                sweep::kSummaryName, sweep::kTimingsName, sweep::kManifestName,
                args.no_plots ? "" : (" and " + (shown / sweep::kPlotsDirName).string() + "/").c_str());
  }
  // The table is complete: runs that could not run are results too (their rows say why),
  // and a job array or a pipeline must go on to the merge.
  const std::int64_t errors = summary["all"]["outcomes"]["error"].get<std::int64_t>();
  if (errors > 0) {
    std::fprintf(stderr, "warning: %s could not run (outcome error; results.csv's reason says why)\n",
                 Counted(errors, "run").c_str());
  }
  return kExitOk;
}

int Check(const SweepArgs& args) {
  const SweepDefinition s = sweep::LoadSweep(args.sweep);
  if (args.every_run) {
    ProgressBar bar("checking " + s.name, static_cast<double>(s.RunCount()), "runs",
                    args.progress ? ProgressBar::Mode::kForced : ProgressBar::Mode::kAuto);
    sweep::CheckEveryRun(s, [&bar](std::int64_t done, std::int64_t) { bar.Update(static_cast<double>(done)); });
    bar.Finish();
  }
  std::printf("sweep %s: %s (%s x %s x %s x %s), base scene %s\n", s.name.c_str(), Counted(s.RunCount(), "run").c_str(),
              Counted(s.GridPoints(), "grid point").c_str(), Counted(s.samples, "sample").c_str(),
              Counted(s.GroupCombos(), "group value").c_str(),
              Counted(static_cast<long long>(s.methods.size()), "method").c_str(), s.base_scene.c_str());
  std::printf("  columns: %s\n", [&s] {
    std::string c;
    for (const std::string& name : s.columns) c += (c.empty() ? "" : ", ") + name;
    return c;
  }().c_str());
  return kExitOk;
}

int Run(const SweepArgs& args) {
  const SweepDefinition s = sweep::LoadSweep(args.sweep);
  sweep::RunOptions options;
  options.out = args.out.empty() ? fs::path("out") / ("sweep-" + s.name) : fs::path(args.out);
  options.threads = args.threads > 0 ? args.threads : DefaultThreads();
  options.shard = sweep::ParseShard(args.shard);
  options.resume = args.resume;
  const ProgressBar::Mode mode =
      args.quiet ? ProgressBar::Mode::kOff : (args.progress ? ProgressBar::Mode::kForced : ProgressBar::Mode::kAuto);
  const std::int64_t total = sweep::ShardRuns(s.RunCount(), options.shard);
  ProgressBar bar("sweep " + s.name, static_cast<double>(total), "runs", mode);
  options.progress = [&bar](std::int64_t done, std::int64_t) { bar.Update(static_cast<double>(done)); };
  int code = kExitOk;
  options.finish = [&](const sweep::RunReport& report) {
    bar.Finish();
    if (!args.quiet) {
      // A sweep run whole is not a shard: no "shard 0/1".
      const std::string shard = options.shard.count == 1 ? "" : ", shard " + sweep::ShardName(options.shard);
      std::printf("sweep %s%s: %s (%lld resumed), %s, %.1f s\n", s.name.c_str(), shard.c_str(),
                  Counted(report.shard_runs, "run").c_str(), static_cast<long long>(report.resumed),
                  Counted(options.threads, "thread").c_str(), report.wall_s);
    }
    code = Summarize(sweep::ManifestOf(s, options.shard), options.out, args, options.out);
  };
  sweep::RunSweep(s, options);
  return code;
}

int Export(const SweepArgs& args) {
  const SweepDefinition s = sweep::LoadSweep(args.sweep, sweep::Laws::kLeave);  // runs no plug-in
  if (args.index < 0 || args.index >= s.RunCount()) {
    throw config::InputError("sweep export: run " + std::to_string(args.index) + " does not exist (the sweep has " +
                             Counted(s.RunCount(), "run") + ", 0 to " + std::to_string(s.RunCount() - 1) + ")");
  }
  std::printf("%s", sweep::ExportRun(s, args.index).c_str());
  return kExitOk;
}

int Merge(const SweepArgs& args) {
  std::vector<fs::path> dirs(args.dirs.begin(), args.dirs.end());
  if (args.out.empty()) throw config::InputError("sweep merge: name the merged directory with --out");
  int code = kExitOk;
  sweep::MergeShards(dirs, args.out, [&](const sweep::SweepManifest& merged, const fs::path& dir) {
    if (!args.quiet) {
      std::printf("merged %s of sweep %s into %s\n", Counted(static_cast<long long>(dirs.size()), "shard").c_str(),
                  merged.name.c_str(), args.out.c_str());
    }
    code = Summarize(merged, dir, args, args.out);
  });
  return code;
}

int Summary(const SweepArgs& args) {
  const fs::path dir = args.dirs.front();
  const common::DirectoryLock lock = sweep::LockResultsDirectory(dir);  // no run may write it meanwhile
  const std::optional<sweep::SweepManifest> manifest = sweep::ReadManifest(dir);
  if (!manifest) throw config::InputError(dir.string() + " holds no sweep (no " + sweep::kManifestName + ")");
  return Summarize(*manifest, dir, args, dir);
}

}  // namespace

int DefaultThreads() {
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
    const int n = std::atoi(slurm);
    if (n > 0) return n;
  }
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return 1;
}

CLI::App* AddSweepCommand(CLI::App* app, SweepArgs* a) {
  CLI::App* sweep = app->add_subcommand(
      "sweep", "Studies over many runs: grids, random samples, methods compared on the same scenarios "
               "(docs/sweep-format.md)");
  sweep->require_subcommand(1);
  const auto add_file = [a](CLI::App* c) {
    c->add_option("sweep", a->sweep, "Sweep file (YAML, see docs/sweep-format.md)")->required();
  };
  const auto add_common = [a](CLI::App* c) {
    c->add_flag("--no-plots", a->no_plots, "Do not draw the summary figures (gnuplot)");
    c->add_flag("--quiet,-q", a->quiet, "Print nothing on success (no progress either)");
  };
  CLI::App* check = sweep->add_subcommand(
      "check", "Load and check a sweep file (each method, group value and grid value, and each distribution's "
               "support, against the base scene); print its run count and columns");
  add_file(check);
  check->add_flag("--every-run", a->every_run,
                  "Also build and check every run's scene before any runs (as many as the sweep has; without it an "
                  "invalid run is its results row, outcome error)");
  check->add_flag("--progress", a->progress, "With --every-run: show progress even when stderr is not a terminal");
  CLI::App* run = sweep->add_subcommand(
      "run", "Run a sweep (or one shard) into DIR: results.csv, timings.csv, sweep.json, summary.json, plots/");
  add_file(run);
  run->add_option("--out,-o", a->out, "Results directory, new or empty (default: out/sweep-<name>)");
  run->add_option("-j,--jobs", a->threads,
                  "Worker threads (default: $SLURM_CPUS_PER_TASK, else the CPUs this process may use)")
      ->check(CLI::Range(1, 4096));
  run->add_option("--shard", a->shard, "Run only the runs with index mod N = K (K counts from 0), e.g. 0/4");
  run->add_flag("--resume", a->resume, "Finish a sweep that was stopped, in its own directory, without redoing runs");
  run->add_flag("--progress", a->progress,
                "Show progress (runs, rate, time left) even when stderr is not a terminal");
  add_common(run);
  CLI::App* exporter = sweep->add_subcommand(
      "export", "Print run I's effective scene (canonical YAML); `testbed run` on it reproduces the run exactly");
  add_file(exporter);
  exporter->add_option("index", a->index, "Run index (0-based, as results.csv's index column)")->required();
  CLI::App* merge = sweep->add_subcommand(
      "merge", "Join the shard directories of one sweep into the results and summary the unsharded sweep gives");
  merge->add_option("shards", a->dirs, "Shard directories (each a complete `sweep run --shard K/N`)")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out,-o", a->out, "Merged results directory (new or empty)")->required();
  add_common(merge);
  sweep->add_subcommand("schema", "Print the sweep file's fixed keys and rejection rules (type, unit, default, "
                                  "constraints) as Markdown tables");
  CLI::App* summary = sweep->add_subcommand("summary", "Recompute and print the summary of a results directory");
  summary->add_option("dir", a->dirs, "Results directory")->required()->expected(1)->check(CLI::ExistingDirectory);
  add_common(summary);
  return sweep;
}

int RunSweepCommand(const CLI::App& sweep, const SweepArgs& args) {
  if (sweep.got_subcommand("check")) return Check(args);
  if (sweep.got_subcommand("run")) return Run(args);
  if (sweep.got_subcommand("export")) return Export(args);
  if (sweep.got_subcommand("merge")) return Merge(args);
  if (sweep.got_subcommand("schema")) {
    std::printf("%s", config::MarkdownTables(sweep::SweepDocTables()).c_str());
    return kExitOk;
  }
  return Summary(args);
}

}  // namespace testbed::app
