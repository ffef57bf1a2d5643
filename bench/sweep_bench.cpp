// The sweep runner's speed, as the sweep issue asks for it: a 10,000-point grid over
// controller.apf.w on scenes/paper/constant-velocity-ppf.yaml (files and plots off).
//  - per-run overhead: materialising run i's scene (Materialize) plus making and writing
//    its row, against RunScene's time for the same scene, over 300 interleaved runs
//    (median of each; target ≤ 10%);
//  - rates: the first 2,000 runs with 1 thread, then all 10,000 with 2 threads, each in a
//    child process of this one (target: 2 threads ≥ 1.6 × the 1-thread rate), and the
//    wall time of the 10,000 runs;
//  - peak RSS (the child's ru_maxrss) of a 1,000-run and of the 10,000-run sweep (target:
//    at most 16 MB more);
//  - the rate of 40 runs of the same scene on the dynamic plant, 2 threads.
// usage: sweep_bench [--quick]   (--quick: 1,000 and 200 runs, to try the harness)
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "sweep/results_table.h"
#include "sweep/sweep_loader.h"
#include "sweep/sweep_runner.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using testbed::sweep::SweepDefinition;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

fs::path Scratch() {
  const fs::path dir = fs::temp_directory_path() / ("testbed_sweep_bench_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path WriteSweep(const fs::path& dir, const std::string& name, long points, const char* plant) {
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << "name: " << name << "\nscene: " << TESTBED_SOURCE_DIR
                   << "/scenes/paper/constant-velocity-ppf.yaml\nkeep: none\n"
                   << "set:\n  plant: " << plant << "\n  output.trajectory: false\n  output.plots: false\n"
                   << "grid:\n  controller.apf.w: {linspace: [0.1, 10, " << points << "]}\n";
  return p;
}

struct ChildResult {
  double wall_s = 0.0;   // RunSweep's wall time
  long max_rss_kb = 0;   // the child's peak resident set
};

// Loads and runs the sweep (or its first `runs` as shard 0 of runs/total) in a child process.
ChildResult RunChild(const fs::path& sweep, const fs::path& out, int threads, testbed::sweep::Shard shard) {
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) std::abort();
  const pid_t pid = fork();
  if (pid == 0) {
    close(pipe_fd[0]);
    const SweepDefinition s = testbed::sweep::LoadSweep(sweep.string());
    testbed::sweep::RunOptions o;
    o.out = out;
    o.threads = threads;
    o.shard = shard;
    const double wall = testbed::sweep::RunSweep(s, o).wall_s;
    if (write(pipe_fd[1], &wall, sizeof wall) != sizeof wall) _exit(1);
    _exit(0);
  }
  close(pipe_fd[1]);
  ChildResult r;
  if (read(pipe_fd[0], &r.wall_s, sizeof r.wall_s) != sizeof r.wall_s) std::abort();
  close(pipe_fd[0]);
  int status = 0;
  struct rusage usage {};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::abort();
  r.max_rss_kb = usage.ru_maxrss;
  return r;
}

// Median overhead and median RunScene time (s) over `samples` runs spread over the grid.
std::pair<double, double> Overhead(const SweepDefinition& s, int samples, const fs::path& dir) {
  std::ofstream rows(dir / "rows.csv");
  std::vector<double> overhead, run;
  for (int k = 0; k < samples; ++k) {
    const std::int64_t i = (s.RunCount() - 1) * k / std::max(1, samples - 1);
    const Clock::time_point t0 = Clock::now();
    const testbed::sweep::MaterializedRun m = testbed::sweep::Materialize(s, i);
    const double t_mat = Seconds(t0);
    const Clock::time_point t1 = Clock::now();
    const testbed::engine::RunResult r = testbed::engine::RunScene(m.scene);
    run.push_back(Seconds(t1));
    const Clock::time_point t2 = Clock::now();
    std::vector<std::string> cells = {std::to_string(i)};
    cells.insert(cells.end(), m.cells.begin(), m.cells.end());
    const std::vector<std::string> metrics = testbed::sweep::MetricCells(r.metrics, s.law_columns);
    cells.insert(cells.end(), metrics.begin(), metrics.end());
    cells.push_back(testbed::sweep::OutcomeName(testbed::sweep::OutcomeOf(r.metrics)));
    cells.push_back("");
    rows << testbed::sweep::CsvLine(cells) << std::flush;
    overhead.push_back(t_mat + Seconds(t2));
  }
  return {Median(overhead), Median(run)};
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const long points = quick ? 1000 : 10000, small = quick ? 200 : 1000;
  const fs::path dir = Scratch();
  const fs::path big = WriteSweep(dir, "w-grid", points, "kinematic");
  const fs::path little = WriteSweep(dir, "w-grid-small", small, "kinematic");
  const fs::path dynamic = WriteSweep(dir, "w-grid-dynamic", 40, "dynamic");

  const Clock::time_point t_load = Clock::now();
  const SweepDefinition s = testbed::sweep::LoadSweep(big.string());
  const double load_s = Seconds(t_load);
  const Clock::time_point t_every = Clock::now();
  testbed::sweep::CheckEveryRun(s);
  const double every_s = Seconds(t_every);
  const auto [overhead_s, run_s] = Overhead(s, 300, dir);
  std::printf("sweep of %ld runs: constant-velocity-ppf, a grid over controller.apf.w\n", points);
  std::printf("  load and check     %.3f s (per axis: each grid value once)\n", load_s);
  std::printf("  every run checked  %.2f s (sweep check --every-run: every run's scene materialised once), %.0fx\n",
              every_s, every_s / load_s);
  std::printf("  per-run overhead   %.1f us median (materialise + row) = %.1f%% of RunScene's median %.2f ms "
              "(target <= 10%%)\n",
              overhead_s * 1e6, 100 * overhead_s / run_s, run_s * 1e3);

  const long one_thread_runs = points / 5;
  const ChildResult j1 = RunChild(big, dir / "j1", 1, {0, 5});
  const ChildResult j2 = RunChild(big, dir / "j2", 2, {0, 1});
  const ChildResult rss_small = RunChild(little, dir / "small", 2, {0, 1});
  const double rate1 = static_cast<double>(one_thread_runs) / j1.wall_s, rate2 = static_cast<double>(points) / j2.wall_s;
  std::printf("  -j 1               %.1f runs/s (%ld runs in %.1f s)\n", rate1, one_thread_runs, j1.wall_s);
  std::printf("  -j 2               %.1f runs/s (%ld runs in %.1f s): %.2fx the -j 1 rate (target >= 1.6x)\n", rate2,
              points, j2.wall_s, rate2 / rate1);
  std::printf("  peak RSS           %.1f MB at %ld runs, %.1f MB at %ld runs: +%.1f MB (target <= 16 MB)\n",
              static_cast<double>(rss_small.max_rss_kb) / 1024, small, static_cast<double>(j2.max_rss_kb) / 1024,
              points, static_cast<double>(j2.max_rss_kb - rss_small.max_rss_kb) / 1024);
  const ChildResult dyn = RunChild(dynamic, dir / "dynamic", 2, {0, 1});
  std::printf("  dynamic plant      %.2f runs/s (40 runs, -j 2, %.1f s)\n", 40 / dyn.wall_s, dyn.wall_s);
  fs::remove_all(dir);
  return 0;
}
