// `testbed sweep` end to end: exit codes and messages for bad input (nothing written),
// export reproducing a run bit for bit, and the shipped cluster recipes: shards through
// GNU parallel and the Slurm array script run directly, merged, equal one process; submit.sh
// against stand-ins for sbatch, squeue, scancel and sinfo (the real Slurm: tests/tools/cluster/).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/test_files.h"

namespace {

namespace fs = std::filesystem;
using testbed::testing_files::Capture;
using testbed::testing_files::Slurp;
using Result = testbed::testing_files::CommandResult;

const std::string kSource = TESTBED_SOURCE_DIR;

Result Cli(const std::string& args) { return Capture(std::string(TESTBED_CLI) + " " + args); }

fs::path Dir(const std::string& name) { return testbed::testing_files::FreshDir("sweep_cli", name, true); }

// A 16-run sweep of 2 s runs.
fs::path WriteSweep(const fs::path& dir, const std::string& extra = "") {
  const fs::path p = dir / "sweep.yaml";
  std::ofstream(p) << "name: cli\nscene: " << kSource << "/scenes/paper/constant-velocity-ppf.yaml\n"
                   << "seed: 2\nset:\n  duration: 2\nkeep: all\n"
                   << "methods:\n  lqr: {controller: {type: lqr, Q: [50, 50, 1, 1, 30], R: [5, 5]}}\n"
                   << "  ppf: {controller.cost: ppf}\nsamples: 8\n"
                   << "random:\n  obstacles[0].motion.velocity: [{uniform: [-0.4, 0]}, {normal: {mean: -0.2, std: 0.1}}]\n"
                   << extra;
  return p;
}

TEST(SweepCli, HelpOnEverySubcommand) {
  for (const std::string sub : {"", " check", " run", " export", " merge", " summary"}) {
    const Result r = Cli("sweep" + sub + " --help");
    EXPECT_EQ(r.code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
  EXPECT_NE(Cli("sweep run --help").out.find("--shard"), std::string::npos);
}

TEST(SweepCli, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = Dir("bad");
  const fs::path sweep = WriteSweep(dir);
  const fs::path out = dir / "out";
  for (const std::string shard : {"3/2", "0/0", "1", "a/2", "-1/2"}) {
    const Result r = Cli("sweep run " + sweep.string() + " --shard " + shard + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << shard << ": " << r.out;
    EXPECT_NE(r.out.find("--shard " + shard), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out)) << shard;
  }
  const fs::path bad = dir / "bad.yaml";
  std::ofstream(bad) << "name: b\nscene: " << kSource << "/scenes/paper/constant-velocity-ppf.yaml\n"
                     << "random:\n  goal.x: {uniform: [3, 1]}\n";
  const Result r = Cli("sweep run " + bad.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find(bad.string() + ":4:21: random.goal.x.uniform: low 3 is above high 1"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(Cli("sweep export " + sweep.string() + " 16").code, 2);
  EXPECT_EQ(Cli("sweep export " + sweep.string() + " -1").code, 2);
}

// Item 5 of the reliability issue: figures for any table, exit 0. Runs of 0.1 s reach
// nothing; a shard of LQR runs alone has no run of the other method.
TEST(SweepCli, ASweepInWhichNoRunReachesDrawsEveryFigure) {
  const fs::path dir = Dir("unreached");
  const fs::path sweep = WriteSweep(dir, "grid:\n  obstacles[0].shape.radius: [0.1, 0.2]\n  goal.y: [0, 0.1]\n");
  std::string text = Slurp(sweep);
  text.replace(text.find("duration: 2"), 11, "duration: 0.1");
  std::ofstream(sweep, std::ios::trunc) << text;
  for (const std::string shard : {"0/1", "0/2"}) {  // shard 0/2 holds only lqr's runs
    const fs::path out = dir / ("out" + shard.substr(0, 1) + shard.substr(2));
    const Result r = Cli("sweep run -q " + sweep.string() + " --shard " + shard + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << shard << ": " << r.out;
    for (const std::string figure : {"reach-time", "clearance-cdf", "success-lqr", "success-ppf"}) {
      EXPECT_TRUE(fs::exists(out / "plots" / (figure + ".png"))) << shard << " " << figure;
      EXPECT_TRUE(fs::exists(out / "plots" / (figure + ".pdf"))) << shard << " " << figure;
    }
    EXPECT_NE(Slurp(out / "plots" / "reach-time.gp").find("no run reached the goal"), std::string::npos);
    EXPECT_EQ(Cli("sweep summary -q " + out.string()).code, 0);
  }
  EXPECT_NE(Slurp(dir / "out02" / "plots" / "success-ppf.gp").find("no runs"), std::string::npos);
}

TEST(SweepCli, SummaryChecksTheTableAgainstTheManifest) {
  const fs::path dir = Dir("summary-check");
  const fs::path out = dir / "out";
  ASSERT_EQ(Cli("sweep run -q --no-plots " + WriteSweep(dir).string() + " --out " + out.string()).code, 0);
  const std::string results = Slurp(out / "results.csv");
  std::ofstream(out / "results.csv", std::ios::trunc) << results.substr(0, results.find('\n') + 1);
  Result r = Cli("sweep summary -q --no-plots " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find((out / "results.csv").string() + ":2: 0 rows where the shard has 16"), std::string::npos) << r.out;
  std::string maybe = results;
  const size_t cell = maybe.find(",false,", maybe.find("\n0,"));
  maybe.replace(cell, 7, ",maybe,");
  std::ofstream(out / "results.csv", std::ios::trunc) << maybe;
  r = Cli("sweep summary -q --no-plots " + out.string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find((out / "results.csv").string() + ":2: column"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'maybe' is not true or false"), std::string::npos) << r.out;
}

// Item 12: sweep run's --out is checked as run's is, with the same messages.
TEST(SweepCli, OutPathsAreCheckedAsRunChecksThem) {
  const fs::path dir = Dir("out-paths");
  const fs::path sweep = WriteSweep(dir);
  std::ofstream(dir / "file") << "x";
  fs::create_symlink(dir / "nowhere", dir / "dangling");
  fs::create_directories(dir / "real");
  fs::create_directory_symlink(dir / "real", dir / "linked");
  const std::string scene = kSource + "/scenes/regression/head-on-none.yaml";
  for (const std::string& out : {(dir / "file" / "sub").string(), (dir / "dangling").string(),
                                (dir / "linked").string(), (dir / std::string(250, 'n')).string()}) {
    const Result swept = Cli("sweep run -q " + sweep.string() + " --out " + out);
    const Result ran = Cli("run -q " + scene + " --out " + out);
    EXPECT_EQ(swept.code, 2) << out << ": " << swept.out;
    EXPECT_EQ(ran.code, 2) << out << ": " << ran.out;
    EXPECT_EQ(swept.out, ran.out) << out;
    EXPECT_EQ(swept.out.find("filesystem error"), std::string::npos) << swept.out;
  }
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
  EXPECT_TRUE(fs::is_empty(dir / "real"));
}

TEST(SweepCli, AnotherSweepsDirectoryIsRefusedUnchanged) {
  const fs::path dir = Dir("other");
  const fs::path out = dir / "out";
  ASSERT_EQ(Cli("sweep run -q --no-plots " + WriteSweep(dir).string() + " --out " + out.string()).code, 0);
  const std::string before = Slurp(out / "results.csv");
  const fs::path changed = Dir("other_changed");
  const Result r = Cli("sweep run -q --resume " + WriteSweep(changed, "description: changed\n").string() +
                       " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("holds results of another sweep"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(out / "results.csv"), before);
}

// The first line of `out` that starts with `start`, or "".
std::string LineOf(const std::string& out, const std::string& start) {
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(start, 0) == 0) return line;
  }
  return "";
}

// The counts the console prints read as English: one run, grid point, sample, group
// value, method, thread and shard in the singular, and a sweep run whole names no shard.
TEST(SweepCli, ConsoleLinesCountOneInTheSingular) {
  const fs::path dir = Dir("counts");
  const std::string base = "scene: " + kSource + "/scenes/paper/constant-velocity-ppf.yaml\n" +
                           "set:\n  duration: 0.1\nkeep: none\n";
  const fs::path one = dir / "one.yaml", two = dir / "two.yaml";
  std::ofstream(one) << "name: one\n" << base;
  std::ofstream(two) << "name: two\n" << base << "samples: 2\ngroups:\n  plant: [kinematic, dynamic]\n"
                     << "grid:\n  goal.y: [0, 0.1]\n"
                     << "methods:\n  lqr: {controller: {type: lqr, Q: [50, 50, 1, 1, 30], R: [5, 5]}}\n"
                     << "  ppf: {controller.cost: ppf}\n";
  const auto check = [](const fs::path& sweep) {
    const Result r = Cli("sweep check " + sweep.string());
    EXPECT_EQ(r.code, 0) << r.out;
    return r.out.substr(0, r.out.find(", base scene "));
  };
  EXPECT_EQ(check(one), "sweep one: 1 run (1 grid point x 1 sample x 1 group value x 1 method)");
  EXPECT_EQ(check(two), "sweep two: 16 runs (2 grid points x 2 samples x 2 group values x 2 methods)");

  const auto run = [&dir](const fs::path& sweep, const std::string& options, const std::string& out) {
    const Result r = Cli("sweep run --no-plots " + options + " " + sweep.string() + " --out " + (dir / out).string());
    EXPECT_EQ(r.code, 0) << r.out;
    const std::string line = LineOf(r.out, "sweep ");
    const size_t time = line.rfind(", ");
    EXPECT_TRUE(line.size() > 2 && line.compare(line.size() - 2, 2, " s") == 0) << line;  // the wall time
    return line.substr(0, time);
  };
  EXPECT_EQ(run(one, "-j 1", "one"), "sweep one: 1 run (0 resumed), 1 thread");
  EXPECT_EQ(run(one, "-j 1 --shard 0/1", "one01"), "sweep one: 1 run (0 resumed), 1 thread");
  EXPECT_EQ(run(two, "-j 2", "two"), "sweep two: 16 runs (0 resumed), 2 threads");
  EXPECT_EQ(run(two, "-j 2 --shard 0/2", "two0"), "sweep two, shard 0/2: 8 runs (0 resumed), 2 threads");
  EXPECT_EQ(run(two, "-j 1 --shard 1/2", "two1"), "sweep two, shard 1/2: 8 runs (0 resumed), 1 thread");

  const auto merge = [&dir](const std::string& shards, const std::string& out) {
    const Result r = Cli("sweep merge --no-plots " + shards + " --out " + (dir / out).string());
    EXPECT_EQ(r.code, 0) << r.out;
    return LineOf(r.out, "merged ");
  };
  EXPECT_EQ(merge((dir / "one").string(), "one-merged"),
            "merged 1 shard of sweep one into " + (dir / "one-merged").string());
  EXPECT_EQ(merge((dir / "two0").string() + " " + (dir / "two1").string(), "two-merged"),
            "merged 2 shards of sweep two into " + (dir / "two-merged").string());

  const Result missing = Cli("sweep export " + one.string() + " 1");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("sweep export: run 1 does not exist (the sweep has 1 run, 0 to 0)"), std::string::npos)
      << missing.out;
  const Result missing2 = Cli("sweep export " + two.string() + " 16");
  EXPECT_NE(missing2.out.find("(the sweep has 16 runs, 0 to 15)"), std::string::npos) << missing2.out;
}

// Runs that could not run are counted too: the last grid point puts the goal on the start
// (each grid value alone passes the load's checks), where no draw passes the rule.
TEST(SweepCli, TheWarningCountsRunsThatCouldNotRunInTheSingularForOne) {
  const fs::path dir = Dir("counts-error");
  for (const std::string samples : {"1", "2"}) {
    const fs::path sweep = dir / ("s" + samples + ".yaml");
    std::ofstream(sweep) << "name: e\nscene: " << kSource << "/scenes/paper/constant-velocity-ppf.yaml\n"
                         << "set:\n  duration: 0.1\nkeep: none\nsamples: " << samples << "\n"
                         << "grid:\n  goal.x: [9, -3]\n  goal.y: [-9, 3]\n"
                         << "random:\n  obstacles[0].motion.velocity: [{uniform: [-0.4, 0]}, 0]\n"
                         << "reject:\n  min_start_goal_distance: 3\n";
    const Result r = Cli("sweep run -q --no-plots " + sweep.string() + " --out " + (dir / samples).string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(LineOf(r.out, "warning: "), "warning: " + std::string(samples == "1" ? "1 run" : "2 runs") +
                                              " could not run (outcome error; results.csv's reason says why)");
  }
}

TEST(SweepCli, ExportedRunReproducesTheSweepsRunBitForBit) {
  const fs::path dir = Dir("export");
  const fs::path sweep = WriteSweep(dir);
  const Result run = Cli("sweep run --no-plots " + sweep.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("success [95% interval]"), std::string::npos) << run.out;
  const Result exported = Cli("sweep export " + sweep.string() + " 13");
  ASSERT_EQ(exported.code, 0);
  std::ofstream(dir / "run13.yaml") << exported.out;
  // No --no-plots: it would change the scene, and its hash, from the one the sweep ran.
  ASSERT_EQ(Cli("run -q " + (dir / "run13.yaml").string() + " --out " + (dir / "single").string()).code, 0);
  EXPECT_EQ(Slurp(dir / "single" / "metrics.json"), Slurp(dir / "out" / "runs" / "13" / "metrics.json"));
  EXPECT_EQ(Slurp(dir / "single" / "trajectory.csv"), Slurp(dir / "out" / "runs" / "13" / "trajectory.csv"));
}

TEST(SweepCli, ShardsThroughGnuParallelMergeIntoTheSingleProcessResult) {
  const fs::path dir = Dir("parallel");
  const fs::path sweep = WriteSweep(dir);
  ASSERT_EQ(Cli("sweep run -q -j 2 " + sweep.string() + " --out " + (dir / "single").string()).code, 0);
  const Result r = Capture("TESTBED=" + std::string(TESTBED_CLI) + " " + kSource + "/tools/cluster/parallel.sh " +
                           sweep.string() + " " + (dir / "sharded").string() + " 3");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const std::string file : {"results.csv", "summary.json", "sweep.json", "plots/clearance-cdf.svg"}) {
    EXPECT_EQ(Slurp(dir / "sharded" / "merged" / file), Slurp(dir / "single" / file)) << file;
  }
}

TEST(SweepCli, TheSlurmArrayScriptRunsAShardPerTaskAndTheMergeJoinsThem) {
  const fs::path dir = Dir("slurm");
  const fs::path sweep = WriteSweep(dir);
  ASSERT_EQ(Cli("sweep run -q --no-plots " + sweep.string() + " --out " + (dir / "single").string()).code, 0);
  const std::string env = "TESTBED=" + std::string(TESTBED_CLI) + " SWEEP=" + sweep.string() +
                          " OUT=" + (dir / "slurm").string() + " SLURM_ARRAY_TASK_COUNT=2 ";
  for (int k = 0; k < 2; ++k) {
    const Result r = Capture(env + "SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " SLURM_CPUS_PER_TASK=2 bash " +
                             kSource + "/tools/cluster/sweep.sbatch");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  const Result merge = Capture(env + "SHARDS=2 bash " + kSource + "/tools/cluster/merge.sbatch");
  ASSERT_EQ(merge.code, 0) << merge.out;
  EXPECT_EQ(Slurp(dir / "slurm" / "merged" / "results.csv"), Slurp(dir / "single" / "results.csv"));
  EXPECT_EQ(Slurp(dir / "slurm" / "merged" / "summary.json"), Slurp(dir / "single" / "summary.json"));
  // Without the array's variables the script says what it needs.
  const Result bare = Capture("SWEEP=x OUT=y bash " + kSource + "/tools/cluster/sweep.sbatch");
  EXPECT_NE(bare.code, 0);
  EXPECT_NE(bare.out.find("submit as a job array"), std::string::npos) << bare.out;
}

// Stand-ins for Slurm's commands on PATH: sbatch records its arguments and answers with a
// job id (4242 for the array, 4243 for the merge; it fails for a partition `nosuch`) and the
// variables the jobs read, squeue prints DIR/queue (what an earlier
// submission left), scancel records its arguments, sinfo says the nodes have 2 CPUs.
fs::path FakeSlurm(const fs::path& dir) {
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  const std::string d = dir.string();
  const std::map<std::string, std::string> scripts = {
      {"sbatch", "echo \"SWEEP=${SWEEP:-} OUT=${OUT:-} SHARDS=${SHARDS:-} $*\" >> " + d +
                     "/sbatch.log\n[[ \"$*\" != *nosuch* ]] || { echo 'sbatch: error: invalid partition' >&2; exit 1; }\n"
                     "if [[ \"$*\" == *--array* ]]; then echo 4242; else echo 4243; fi"},
      {"squeue", "echo \"$*\" >> " + d + "/squeue.log\ncat " + d + "/queue 2>/dev/null || true"},
      {"scancel", "echo \"$*\" >> " + d + "/scancel.log"},
      {"sinfo", "printf '2\\n2\\n'"}};
  for (const auto& [name, body] : scripts) {
    std::ofstream(bin / name) << "#!/bin/bash\n" << body << "\n";
    fs::permissions(bin / name, fs::perms::owner_all);
  }
  return bin;
}

// submit.sh's command line with the stand-ins first on PATH.
std::string Submit(const fs::path& dir, const std::string& args) {
  return "PATH=" + (dir / "bin").string() + ":$PATH TESTBED=" + std::string(TESTBED_CLI) + " bash " + kSource +
         "/tools/cluster/submit.sh " + args;
}

// The two sbatch command lines of a submission.
std::pair<std::string, std::string> Submissions(const fs::path& dir) {
  const std::string log = Slurp(dir / "sbatch.log");
  const size_t nl = log.find('\n');
  return {log.substr(0, nl), log.substr(nl + 1)};
}

TEST(SweepCli, TheClusterScriptsSayHowToUseThem) {
  for (const std::string script : {"submit.sh", "parallel.sh", "one_node_slurm.sh"}) {
    const std::string path = kSource + "/tools/cluster/" + script;
    const Result help = Capture("bash " + path + " --help");
    EXPECT_EQ(help.code, 0) << script;
    EXPECT_NE(help.out.find("tools/cluster/" + script + " "), std::string::npos) << help.out;
    const Result bare = Capture("bash " + path);
    EXPECT_EQ(bare.code, 2) << script;
    EXPECT_EQ(bare.out, help.out) << script;
  }
}

TEST(SweepCli, SubmitSubmitsTheArrayAndAMergeThatWaitsForIt) {
  const fs::path dir = Dir("submit");
  FakeSlurm(dir);
  const fs::path sweep = WriteSweep(dir), out = dir / "out";
  const Result r = Capture(Submit(dir, sweep.string() + " " + out.string() + " 3 -c 2 -p debug --time=10"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("submit.sh: using " + fs::canonical(TESTBED_CLI).string() + " (testbed "), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("submitted array job 4242 (3 shards, 2 CPU(s) each) and merge job 4243"), std::string::npos)
      << r.out;
  const auto [array, merge] = Submissions(dir);
  EXPECT_NE(array.find("--array=0-2"), std::string::npos) << array;
  EXPECT_NE(array.find("--cpus-per-task=2"), std::string::npos) << array;
  EXPECT_NE(array.find("--job-name=testbed-sweep.out."), std::string::npos) << array;
  EXPECT_EQ(array.find("--dependency"), std::string::npos) << array;  // nothing earlier in the queue
  EXPECT_EQ(array.rfind("SWEEP=" + sweep.string() + " OUT=" + out.string() + " SHARDS= ", 0), 0) << array;
  EXPECT_NE(array.find("tools/cluster/sweep.sbatch"), std::string::npos) << array;
  EXPECT_NE(merge.find("--dependency=afterok:4242"), std::string::npos) << merge;
  EXPECT_NE(merge.find("--job-name=testbed-merge.out."), std::string::npos) << merge;
  EXPECT_EQ(merge.rfind("SWEEP= OUT=" + out.string() + " SHARDS=3 ", 0), 0) << merge;
  EXPECT_NE(merge.find("tools/cluster/merge.sbatch"), std::string::npos) << merge;
  EXPECT_EQ(merge.find("--cpus-per-task"), std::string::npos) << merge;  // the merge takes one CPU
  for (const std::string& job : {array, merge}) {
    EXPECT_NE(job.find("-p debug --time=10 "), std::string::npos) << job;  // the options reach both
  }
  // Without -c a task has one CPU.
  fs::remove(dir / "sbatch.log");
  ASSERT_EQ(Capture(Submit(dir, sweep.string() + " " + out.string() + " 3")).code, 0);
  EXPECT_NE(Submissions(dir).first.find("--cpus-per-task=1 "), std::string::npos) << Submissions(dir).first;
  // A comma in a path reaches the jobs whole (--export's list would split it there).
  fs::remove(dir / "sbatch.log");
  const fs::path comma = dir / "a,b";
  ASSERT_EQ(Capture(Submit(dir, sweep.string() + " '" + comma.string() + "' 2")).code, 0);
  EXPECT_EQ(Submissions(dir).first.rfind("SWEEP=" + sweep.string() + " OUT=" + comma.string() + " ", 0), 0)
      << Submissions(dir).first;
  EXPECT_NE(Submissions(dir).first.find("--export=ALL "), std::string::npos) << Submissions(dir).first;
  // sbatch refusing the array: nothing submitted, and the OUT it made is gone again.
  fs::remove(dir / "sbatch.log");
  const Result refused = Capture(Submit(dir, sweep.string() + " " + (dir / "new").string() + " 2 -p nosuch"));
  EXPECT_EQ(refused.code, 1) << refused.out;
  EXPECT_NE(refused.out.find("sbatch: error: invalid partition"), std::string::npos) << refused.out;
  EXPECT_NE(refused.out.find("submit.sh: nothing was submitted"), std::string::npos) << refused.out;
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_EQ(Slurp(dir / "sbatch.log").find("--dependency=afterok"), std::string::npos);  // no merge tried
}

TEST(SweepCli, SubmitRefusesWhatWouldNeverRunAndSubmitsNothing) {
  const fs::path dir = Dir("submit-refused");
  FakeSlurm(dir);
  const fs::path sweep = WriteSweep(dir), out = dir / "out";
  std::ofstream(dir / "bad.yaml") << "name: b\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir / "bad.yaml").string() + " " + out.string() + " 3", "bad.yaml"},
      {sweep.string() + " " + out.string() + " 0", "SHARDS must be a whole number from 1 to 999999, not '0'"},
      {sweep.string() + " " + out.string() + " 3 -c 4",
       "--cpus-per-task 4: no node has more than 2 CPUs; the tasks would never start"},
      {sweep.string() + " " + out.string() + " 3 --cpus-per-task=0", "--cpus-per-task must be a whole number from 1 to 999999, not '0'"},
      {sweep.string() + " " + out.string() + " 3 --array=0-9", "--array=0-9 is set by submit.sh itself; leave it out"},
      {sweep.string() + " " + out.string() + " 3 -J mine", "-J is set by submit.sh itself"},
      {sweep.string() + " " + out.string() + " 3 -o my.out", "-o is set by submit.sh itself"},
      // sbatch takes an unambiguous prefix of a long option as the option.
      {sweep.string() + " " + out.string() + " 3 --job=mine", "--job=mine: write the option out in full (--job-name?)"},
      {sweep.string() + " " + out.string() + " 3 --dep=afterok:1", "--dep=afterok:1: write the option out in full"},
      {sweep.string() + " " + out.string() + " 3 --cpus=2", "--cpus=2: write the option out in full (--cpus-per-task?)"},
      // Leading zeros: bash would read 09 as a bad octal number and skip the CPU check.
      {sweep.string() + " " + out.string() + " 3 -c 09", "--cpus-per-task must be a whole number from 1 to 999999, not '09'"},
      {sweep.string() + " " + out.string() + " 08", "SHARDS must be a whole number from 1 to 999999, not '08'"}};
  for (const auto& [args, message] : cases) {
    const Result r = Capture(Submit(dir, args));
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << args << ": " << r.out;
    EXPECT_FALSE(fs::exists(dir / "sbatch.log")) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  // --help anywhere is help, not an option for sbatch.
  const Result help = Capture(Submit(dir, sweep.string() + " " + out.string() + " 3 --help"));
  EXPECT_EQ(help.code, 0) << help.out;
  EXPECT_NE(help.out.find("tools/cluster/submit.sh SWEEP OUT SHARDS"), std::string::npos) << help.out;
  EXPECT_FALSE(fs::exists(dir / "sbatch.log"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(SweepCli, SubmitAgainCancelsThePendingMergeAndWaitsForWhatIsStillQueued) {
  // An earlier submission: its array 4100 has a task still running, its merge 4101 pends
  // for ever after a cancelled task.
  const fs::path dir = Dir("submit-again");
  FakeSlurm(dir);
  const fs::path sweep = WriteSweep(dir), out = dir / "out";
  ASSERT_EQ(Capture(Submit(dir, sweep.string() + " " + out.string() + " 3")).code, 0);
  const std::string name = Submissions(dir).first.substr(Submissions(dir).first.find("--job-name=") + 11);
  const std::string tag = name.substr(std::string("testbed-sweep.").size(), name.find(' ') - 14);
  std::ofstream(dir / "queue") << "4100 4100_2 testbed-sweep." << tag << " RUNNING None\n"
                               << "4101 4101 testbed-merge." << tag << " PENDING DependencyNeverSatisfied\n";
  fs::remove(dir / "sbatch.log");
  const Result r = Capture(Submit(dir, sweep.string() + " " + out.string() + " 3"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("cancelled the pending merge job 4101 of an earlier submission (DependencyNeverSatisfied)"),
            std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the array starts after job(s) 4100 of an earlier submission end"), std::string::npos) << r.out;
  EXPECT_EQ(Slurp(dir / "scancel.log"), "4101\n");
  EXPECT_NE(Slurp(dir / "squeue.log").find("-n testbed-sweep." + tag + ",testbed-merge." + tag), std::string::npos);
  const auto [array, merge] = Submissions(dir);
  EXPECT_NE(array.find("--dependency=afterany:4100 "), std::string::npos) << array;
  EXPECT_NE(merge.find("--dependency=afterok:4242"), std::string::npos) << merge;
  // Another results directory's jobs have another tag: not touched (squeue filters by name).
  fs::remove(dir / "sbatch.log");
  fs::remove(dir / "queue");
  fs::remove(dir / "scancel.log");
  ASSERT_EQ(Capture(Submit(dir, sweep.string() + " " + (dir / "other").string() + " 3")).code, 0);
  EXPECT_EQ(Submissions(dir).first.find("testbed-sweep." + tag), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "scancel.log"));
}

TEST(SweepCli, TheClusterScriptsRunTheBuildBesideThemThenTheOneOnPath) {
  // The scripts copied into a tree of their own, with a stand-in testbed (a wrapper of the
  // real one) beside them in build/, or on PATH, or nowhere.
  const fs::path dir = fs::canonical(Dir("find-testbed"));  // the scripts print resolved paths
  fs::create_directories(dir / "repo" / "tools" / "cluster");
  for (const std::string f : {"parallel.sh", "common.sh"}) {
    fs::copy_file(kSource + "/tools/cluster/" + f, dir / "repo" / "tools" / "cluster" / f);
  }
  const auto wrapper = [&](const fs::path& at) {
    fs::create_directories(at.parent_path());
    std::ofstream(at) << "#!/bin/sh\nexec " << TESTBED_CLI << " \"$@\"\n";
    fs::permissions(at, fs::perms::owner_all);
  };
  const fs::path sweep = WriteSweep(dir);
  const std::string script = "bash " + (dir / "repo" / "tools" / "cluster" / "parallel.sh").string() + " " +
                             sweep.string() + " " + (dir / "out").string() + " 2";
  // PATH without any testbed (the build directory of this test is not on it).
  const std::string path = "env -u TESTBED PATH=" + (dir / "bin").string() + ":/usr/bin:/bin ";
  Result r = Capture(path + script);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("parallel.sh: no testbed executable: not at " + (dir / "repo" / "build" / "testbed").string() +
                       " (tools/setup.sh builds it), not on PATH; set TESTBED to its path"),
            std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out"));
  wrapper(dir / "bin" / "testbed");
  r = Capture(path + script);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("parallel.sh: using " + (dir / "bin" / "testbed").string() + " (testbed "), std::string::npos)
      << r.out;
  wrapper(dir / "repo" / "build" / "testbed");
  r = Capture(path + script);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("parallel.sh: using " + (dir / "repo" / "build" / "testbed").string()), std::string::npos)
      << r.out;
  r = Capture("TESTBED=" + (dir / "nothing").string() + " " + script);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("TESTBED=" + (dir / "nothing").string() + " is not an executable"), std::string::npos) << r.out;
}

TEST(SweepCli, TheOneNodeClusterStopsOnlyItsOwnDaemons) {
  // A PID file naming a process that is not this cluster's daemon (a stale one, after a
  // reboot, say): stop leaves that process alone, in a DIR it made or not.
  const fs::path dir = Dir("one-node-stop");
  fs::create_directories(dir / "run");
  FILE* sleeper = popen("sleep 30 & echo $!", "r");
  char buf[32] = {};
  ASSERT_NE(fgets(buf, sizeof buf, sleeper), nullptr);
  const std::string pid = std::string(buf).substr(0, std::string(buf).find('\n'));
  pclose(sleeper);
  for (const std::string daemon : {"slurmd", "slurmctld", "munged"}) std::ofstream(dir / "run" / (daemon + ".pid")) << pid;
  const std::string stop = "bash " + kSource + "/tools/cluster/one_node_slurm.sh stop " + dir.string();
  Result r = Capture(stop);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find(dir.string() + " holds no cluster this script started; nothing stopped"), std::string::npos)
      << r.out;
  std::ofstream(dir / "slurm.conf") << "# Written by tools/cluster/one_node_slurm.sh for a one-node test cluster.\n";
  r = Capture(stop);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("no daemon of " + dir.string() + " was running"), std::string::npos) << r.out;
  EXPECT_EQ(Capture("kill -0 " + pid).code, 0) << "stop killed a process that was not its daemon";
  Capture("kill " + pid);
}

TEST(SweepCli, AFailedShardStopsGnuParallelWithItsStatusAndARerunResumes) {
  const fs::path dir = Dir("parallel-fails");
  const fs::path sweep = WriteSweep(dir);
  ASSERT_EQ(Cli("sweep run -q -j 2 " + sweep.string() + " --out " + (dir / "single").string()).code, 0);
  // Shard 1's directory holds a file of the user's: that shard refuses it (exit 2).
  fs::create_directories(dir / "sharded" / "shard-1-of-3");
  std::ofstream(dir / "sharded" / "shard-1-of-3" / "notes.txt") << "mine\n";
  const std::string command = "TESTBED=" + std::string(TESTBED_CLI) + " bash " + kSource + "/tools/cluster/parallel.sh " +
                              sweep.string() + " " + (dir / "sharded").string() + " 3";
  Result r = Capture(command);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is not empty and holds no sweep"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("parallel.sh: a shard failed with exit 2 (its command and its message, if it had time to "
                       "print one, are above); the other shards were stopped. Run the same command again to resume."),
            std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "sharded" / "merged"));
  EXPECT_EQ(Slurp(dir / "sharded" / "shard-1-of-3" / "notes.txt"), "mine\n");
  fs::rename(dir / "sharded" / "shard-1-of-3" / "notes.txt", dir / "notes.txt");
  r = Capture(command);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(Slurp(dir / "sharded" / "merged" / "results.csv"), Slurp(dir / "single" / "results.csv"));
  r = Capture(command);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("already holds the merged results"), std::string::npos) << r.out;
  // Bad counts and extra arguments are refused before anything runs.
  for (const std::string& args : {std::string(" 3 08"), std::string(" 0"), std::string(" 3 1 extra")}) {
    r = Capture(command.substr(0, command.size() - 2) + args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
  }
  EXPECT_NE(Capture(command + " 08").out.find("THREADS_PER_SHARD must be a whole number from 1 to 999999, not '08'"),
            std::string::npos);
}

}  // namespace
