#include "sweep/sweep_runner.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <map>
#include <tuple>

#include "common/atomic_file.h"
#include "config/config_issue.h"
#include "sweep/results_check.h"
#include "sweep/sweep_loader.h"
#include "sweep/sweep_merge.h"
#include "sweep/sweep_plots.h"
#include "sweep/sweep_summary.h"
#include "tests/sweep/sweep_test_files.h"

namespace testbed::sweep {
namespace {

namespace fs = std::filesystem;
using testing_files::Slurp;

fs::path Dir(const std::string& name) { return testing_files::FreshDir("sweep_runner", name, false); }

// 2 methods × 2 grid points × 5 samples, 3 s runs: 20 runs in well under a second.
SweepDefinition Small() {
  const fs::path file = testing::WriteSweep(testing_files::FreshDir("sweep_runner", "file", true),
                                            "seed: 5\nset:\n  duration: 3\nkeep: none\n"
                                            "methods:\n  lqr: {controller: {type: lqr, Q: [50, 50, 1, 1, 30], R: [5, 5]}}\n"
                                            "  ppf: {controller.cost: ppf}\n"
                                            "grid:\n  obstacles[0].shape.radius: [0.1, 0.3]\nsamples: 5\n"
                                            "random:\n  goal.x: {uniform: [0, 2]}\n");
  return LoadSweep(file.string());
}

// `dir`'s results.csv cut to its header and `rows` rows (and `extra` bytes more), as a
// kill leaves it.
void CutResults(const fs::path& dir, int rows, size_t extra = 0) {
  const std::string results = Slurp(dir / kResultsName);
  size_t cut = 0;
  for (int line = 0; line <= rows; ++line) cut = results.find('\n', cut) + 1;
  std::ofstream(dir / kResultsName, std::ios::trunc) << results.substr(0, cut + extra);
}

RunReport RunInto(const SweepDefinition& s, const fs::path& out, int threads, Shard shard = {}, bool resume = false) {
  RunOptions o;
  o.out = out;
  o.threads = threads;
  o.shard = shard;
  o.resume = resume;
  return RunSweep(s, o);
}

TEST(SweepRunner, RowsAreTheSameBytesWhateverTheThreadCount) {
  const SweepDefinition s = Small();
  const fs::path one = Dir("j1"), two = Dir("j2");
  const RunReport r1 = RunInto(s, one, 1);
  RunInto(s, two, 2);
  EXPECT_EQ(r1.ran, 20);
  const std::string results = Slurp(one / kResultsName);
  EXPECT_EQ(results, Slurp(two / kResultsName));
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), 21);
  const ResultsTable t = ReadResults(one / kResultsName);
  for (size_t k = 0; k < t.rows.size(); ++k) EXPECT_EQ(t.rows[k][0], std::to_string(k));  // in run order
  EXPECT_EQ(Slurp(one / kManifestName), Slurp(two / kManifestName));
}

TEST(SweepRunner, MergedShardsEqualTheWholeSweep) {
  const SweepDefinition s = Small();
  const fs::path whole = Dir("whole");
  RunInto(s, whole, 2);
  std::vector<fs::path> shards;
  for (std::int64_t k = 0; k < 3; ++k) {
    shards.push_back(Dir("shard" + std::to_string(k)));
    RunInto(s, shards.back(), 1, {k, 3});
  }
  const fs::path merged = Dir("merged");
  MergeShards(shards, merged);
  EXPECT_FALSE(fs::exists(merged / kRunsDirName));  // keep: none
  EXPECT_EQ(Slurp(merged / kResultsName), Slurp(whole / kResultsName));
  EXPECT_EQ(Slurp(merged / kManifestName), Slurp(whole / kManifestName));
  const ResultsTable timings = ReadResults(merged / kTimingsName);
  ASSERT_EQ(timings.rows.size(), 20u);
  for (size_t k = 0; k < timings.rows.size(); ++k) EXPECT_EQ(timings.rows[k][0], std::to_string(k));
  const SweepManifest m = *ReadManifest(whole);
  EXPECT_EQ(Summarize(m, ReadResults(merged / kResultsName)).dump(), Summarize(m, ReadResults(whole / kResultsName)).dump());
  // Missing, repeated and mismatched shards are refused, and nothing is written.
  const fs::path refused = Dir("refused");
  EXPECT_THROW(MergeShards({shards[0], shards[2]}, refused), config::InputError);
  EXPECT_THROW(MergeShards({shards[0], shards[1], shards[1]}, refused), config::InputError);
  EXPECT_THROW(MergeShards({shards[0], shards[1], whole}, refused), config::InputError);
  EXPECT_FALSE(fs::exists(refused));
}

TEST(SweepRunner, ResumeFinishesAKilledSweepWithoutRedoingRuns) {
  const SweepDefinition s = Small();
  const fs::path whole = Dir("resume_whole"), killed = Dir("resume_killed");
  RunInto(s, whole, 2);
  RunInto(s, killed, 2);
  // As a kill leaves it: 7 complete rows, half of the 8th, the manifest incomplete.
  const std::string results = Slurp(whole / kResultsName);
  CutResults(killed, 7, 10);
  std::string manifest = Slurp(killed / kManifestName);
  manifest.replace(manifest.find("\"complete\": true"), 16, "\"complete\": false");
  std::ofstream(killed / kManifestName, std::ios::trunc) << manifest;

  EXPECT_THROW(RunInto(s, killed, 2), config::InputError);  // without --resume: refused
  const RunReport r = RunInto(s, killed, 2, {}, true);
  EXPECT_EQ(r.resumed, 7);
  EXPECT_EQ(r.ran, 13);
  EXPECT_EQ(Slurp(killed / kResultsName), results);
  EXPECT_EQ(Slurp(killed / kManifestName), Slurp(whole / kManifestName));
  const std::string timings = Slurp(killed / kTimingsName);
  EXPECT_EQ(std::count(timings.begin(), timings.end(), '\n'), 21);
}

// What --resume keeps of results.csv and timings.csv is checked as a summary and a merge
// check it: a bad cell is exit 2 before any run, and the file is left as it was.
TEST(SweepRunner, ResumeRefusesARowItWouldKeepWrongly) {
  const SweepDefinition s = Small();
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases = {
      {kResultsName, ",false,", ",maybe,", "'maybe' is not true or false"},
      {kTimingsName, "\n2,", "\n2,abc", "is not a finite number >= 0"}};
  for (const auto& [file, from, to, want] : cases) {
    const fs::path dir = Dir("resume_bad_" + file);
    RunInto(s, dir, 1);
    CutResults(dir, 5);
    std::string text = Slurp(dir / file);
    text.replace(text.find(from), from.size(), to);
    std::ofstream(dir / file, std::ios::trunc) << text;
    try {
      RunInto(s, dir, 1, {}, true);
      ADD_FAILURE() << "resumed over a bad row of " << file;
    } catch (const config::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
    EXPECT_EQ(Slurp(dir / file), text);
  }
}

// Rows written when a method's law declared other run values (a rebuilt plug-in) are not
// resumed under today's columns: refused, the file left as it was.
TEST(SweepRunner, ResumeRefusesRowsWrittenUnderOtherLawColumns) {
  SweepDefinition s = Small();
  const fs::path dir = Dir("resume_law_columns");
  RunInto(s, dir, 1);
  CutResults(dir, 5);
  const std::string before = Slurp(dir / kResultsName);
  s.law_columns.push_back("plugin.new_value");
  try {
    RunInto(s, dir, 1, {}, true);
    ADD_FAILURE() << "resumed under other law columns";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a method's law declares other run values"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Slurp(dir / kResultsName), before);
}

TEST(SweepRunner, ResumeStartsOverWhenTheResultsFileIsGone) {
  const SweepDefinition s = Small();
  const fs::path whole = Dir("gone_whole"), gone = Dir("gone");
  RunInto(s, whole, 2);
  RunInto(s, gone, 2);
  fs::remove(gone / kResultsName);
  EXPECT_EQ(RunInto(s, gone, 2, {}, true).ran, 20);
  EXPECT_EQ(Slurp(gone / kResultsName), Slurp(whole / kResultsName));
}

TEST(SweepRunner, AKeptRunThatCannotBeWrittenStopsTheSweep) {
  SweepDefinition s = Small();
  s.keep = Keep::kAll;
  const fs::path dir = Dir("unwritable");
  RunInto(s, dir, 1);
  CutResults(dir, 4);
  fs::remove_all(dir / kRunsDirName);
  std::ofstream(dir / kRunsDirName) << "a file where runs/ should be";
  try {
    RunInto(s, dir, 2, {}, true);
    ADD_FAILURE() << "the sweep went on";
  } catch (const config::InputError& e) {
    ADD_FAILURE() << "a failed write is not bad input: " << e.what();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(kRunsDirName), std::string::npos) << e.what();
  }
  // What was written are whole rows of the runs that came before.
  const ResultsTable t = ReadResults(dir / kResultsName);
  for (size_t k = 0; k < t.rows.size(); ++k) EXPECT_EQ(t.rows[k][0], std::to_string(k));
  EXPECT_LT(t.rows.size(), 20u);
}

TEST(SweepRunner, RefusesAnotherSweepsDirectoryAndChangesNothing) {
  const SweepDefinition s = Small();
  const fs::path dir = Dir("other");
  RunInto(s, dir, 1);
  const std::string before = Slurp(dir / kResultsName);
  SweepDefinition other = s;
  other.sweep_hash = "0000000000000000";
  EXPECT_THROW(RunInto(other, dir, 1, {}, true), config::InputError);
  EXPECT_THROW(RunInto(s, dir, 1, {1, 2}, true), config::InputError);  // another shard
  EXPECT_EQ(Slurp(dir / kResultsName), before);
  const fs::path foreign = Dir("foreign");
  fs::create_directories(foreign);
  std::ofstream(foreign / "notes.txt") << "mine";
  EXPECT_THROW(RunInto(s, foreign, 1), config::InputError);
  EXPECT_EQ(Slurp(foreign / "notes.txt"), "mine");
}

TEST(SweepRunner, ARunThatThrowsIsAnErrorRowWithItsReason) {
  SweepDefinition s = Small();
  s.grid[0].values[1] = config::Node::Scalar("-1", false, {});  // a negative radius, past the loader's checks
  const RunRow row = RunOne(s, 10, nullptr);  // grid point 1, sample 0, method lqr
  EXPECT_EQ(row.outcome, Outcome::kError);
  const std::vector<std::string> cells = *ParseCsvLine(std::string_view(row.line).substr(0, row.line.size() - 1));
  EXPECT_EQ(cells.size(), HeaderColumns(s.columns, s.law_columns).size());
  EXPECT_EQ(cells[0], "10");
  EXPECT_EQ(cells[1], "lqr");
  EXPECT_EQ(cells[cells.size() - 2], "error");
  EXPECT_NE(cells.back().find("radius"), std::string::npos) << cells.back();
}

TEST(SweepRunner, MergeGathersTheKeptRunsOfEveryShard) {
  SweepDefinition s = Small();
  s.keep = Keep::kAll;
  std::vector<fs::path> shards;
  for (std::int64_t k = 0; k < 2; ++k) {
    shards.push_back(Dir("kept_shard" + std::to_string(k)));
    RunInto(s, shards.back(), 1, {k, 2});
  }
  const fs::path merged = Dir("kept_merged");
  MergeShards(shards, merged);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(Slurp(merged / kRunsDirName / std::to_string(i) / "metrics.json"),
              Slurp(shards[static_cast<size_t>(i % 2)] / kRunsDirName / std::to_string(i) / "metrics.json"))
        << i;
  }
}

// Every file below `dir`, hidden ones too, with its bytes.
std::map<std::string, std::string> FilesBelow(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[e.path().lexically_relative(dir).string()] = Slurp(e.path());
  }
  return files;
}

void WriteText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// A merge writes through a staging directory, as a run does: killed half-way it leaves
// only that (marked as the staging of its directory), which the next merge clears; failing
// half-way it leaves nothing. Either way the next merge writes what a clean one writes.
class StagedMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    SweepDefinition s = Small();
    s.keep = Keep::kAll;
    for (std::int64_t k = 0; k < 2; ++k) {
      shards_.push_back(Dir("staged_shard" + std::to_string(k)));
      RunInto(s, shards_.back(), 1, {k, 2});
    }
  }
  // A fresh directory `merged` in a scratch folder of its own (its hidden siblings too).
  static fs::path Out(const std::string& name) {
    return testing_files::FreshDir("sweep_runner", name, true) / "merged";
  }
  static fs::path StagingOf(const fs::path& out) { return out.parent_path() / ".merged.testbed-staging"; }
  // The merge, its summary written as `sweep merge` writes it: in the directory being merged.
  void Merge(const fs::path& out, const std::function<void(const fs::path& dir)>& midway = {}) const {
    MergeShards(shards_, out, [&](const SweepManifest& m, const fs::path& dir) {
      EXPECT_FALSE(fs::exists(out));  // nothing in place before the summary is written
      common::WriteFileAtomically(dir / kSummaryName, Summarize(m, ReadResults(dir / kResultsName)).dump(2));
      if (midway) midway(dir);
    });
  }
  std::vector<fs::path> shards_;
};

TEST_F(StagedMerge, AMergeKilledHalfWayLeavesOnlyAStagingTheNextMergeClears) {
  const fs::path clean = Out("merge_clean");
  Merge(clean);
  ASSERT_TRUE(fs::exists(clean / kSummaryName));
  EXPECT_FALSE(fs::exists(StagingOf(clean)));

  // As a kill leaves it: the staging marked by its claim, half the files in it.
  const fs::path out = Out("merge_killed");
  WriteText(StagingOf(out) / ".testbed-staging", "merged\n");
  WriteText(StagingOf(out) / kResultsName, "index,method\n0,lq");
  WriteText(StagingOf(out) / kRunsDirName / "3" / "metrics.json", "{");
  Merge(out);
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  EXPECT_EQ(FilesBelow(out), FilesBelow(clean));
}

TEST_F(StagedMerge, AMergeFailingHalfWayLeavesNothingAndTheNextOneWritesAll) {
  const fs::path clean = Out("merge_clean2");
  Merge(clean);
  const fs::path out = Out("merge_failed");
  try {
    Merge(out, [](const fs::path& dir) {
      throw std::runtime_error("cannot write '" + (dir / kPlotsDirName).string() + "'");
    });
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + (out / kPlotsDirName).string() + "'");  // as it will be named
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  Merge(out);
  EXPECT_EQ(FilesBelow(out), FilesBelow(clean));
  // Merged once, the directory is not merged into again.
  try {
    Merge(out);
    ADD_FAILURE() << "merged into a merged directory";
  } catch (const config::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              out.string() + " exists and is not an empty directory: merge writes into a new one");
  }
  EXPECT_EQ(FilesBelow(out), FilesBelow(clean));
}

// A sweep killed while writing its first sweep.json leaves sweep.json.partial alone in
// its directory: the next run claims the directory; beside a file of the user's it is
// refused and both stay.
TEST(SweepRunner, ADirectoryLeftByAClaimKilledWhileWritingSweepJsonIsClaimedAgain) {
  const SweepDefinition s = Small();
  const fs::path dir = Dir("killed_claim");
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.json.partial") << "{\"na";
  RunInto(s, dir, 1, {}, /*resume=*/true);
  EXPECT_TRUE(fs::exists(dir / kManifestName));
  EXPECT_FALSE(fs::exists(dir / "sweep.json.partial"));

  const fs::path mine = Dir("killed_claim_mine");
  fs::create_directories(mine);
  std::ofstream(mine / "sweep.json.partial") << "{\"na";
  std::ofstream(mine / "notes.txt") << "mine\n";
  EXPECT_THROW(RunInto(s, mine, 1, {}, /*resume=*/true), config::InputError);
  EXPECT_TRUE(fs::exists(mine / "sweep.json.partial"));
  EXPECT_EQ(Slurp(mine / "notes.txt"), "mine\n");
}

TEST(SweepRunner, KeepsTheOutputsOfTheRunsKeepSelects) {
  SweepDefinition s = Small();
  s.keep = Keep::kAll;
  const fs::path dir = Dir("keep");
  RunInto(s, dir, 2);
  EXPECT_TRUE(fs::exists(dir / kRunsDirName / "19" / "metrics.json"));
  EXPECT_TRUE(fs::exists(dir / kRunsDirName / "19" / "scene.yaml"));
  s.keep = Keep::kFailures;
  const fs::path failures = Dir("keep_failures");
  RunInto(s, failures, 2);
  const ResultsTable t = ReadResults(failures / kResultsName);
  for (const auto& row : t.rows) {
    EXPECT_EQ(fs::exists(failures / kRunsDirName / row[0]), row[t.Column("outcome")] != "success") << row[0];
  }
}

// Item 6 of the reliability issue: the summary is written while the sweep still holds
// its directory, so that a --resume (or a summary) in between cannot share it.
TEST(SweepRunner, TheDirectoryStaysLockedUntilFinishHasWrittenTheSummary) {
  const SweepDefinition s = Small();
  const fs::path out = Dir("locked");
  RunOptions o;
  o.out = out;
  bool busy = false;
  o.finish = [&](const RunReport&) {
    try {
      LockResultsDirectory(out);
    } catch (const config::InputError& e) {
      busy = std::string(e.what()).find("in use by another testbed process") != std::string::npos;
    }
  };
  RunSweep(s, o);
  EXPECT_TRUE(busy);
  EXPECT_NO_THROW(LockResultsDirectory(out));  // released after
}

// Item 10: a run the load did not build is checked as it runs; an invalid one is its row,
// outcome error, with the reason placed at the entry that made it.
TEST(SweepRunner, AnInvalidRunIsItsErrorRowAndTheOthersRun) {
  const fs::path file = testing::WriteSweep(testing_files::FreshDir("sweep_runner", "combo_file", true),
                                            "keep: none\nset:\n  duration: 1\n"
                                            "grid:\n  dt: [0.001, 0.002]\n  control_period: [0.01, 0.003]\n");
  const SweepDefinition s = LoadSweep(file.string());
  const fs::path out = Dir("combo");
  const RunReport r = RunInto(s, out, 2);
  EXPECT_EQ(r.outcomes[static_cast<size_t>(Outcome::kError)], 1);
  const ResultsTable t = ReadResults(out / kResultsName);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[3][t.Column("outcome")], "error");
  const std::string reason = t.rows[3][t.Column("reason")];
  EXPECT_NE(reason.find(file.string() + ":8:26: grid.control_period: "), std::string::npos) << reason;
  EXPECT_NE(reason.find("run 3 (method base, grid point 3: dt=0.002 control_period=0.003) is not a valid scene"),
            std::string::npos) << reason;
  for (size_t k = 0; k < 3; ++k) EXPECT_NE(t.rows[k][t.Column("outcome")], "error") << k;
}

// Item 4: everything merge reads from a shard directory is checked, exit 2 naming the
// file and the field or line; nothing is written.
class MergeInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    s_ = Small();
    for (int k = 0; k < 3; ++k) {
      shards_.push_back(Dir("merge_in_" + std::to_string(k)));
      RunInto(s_, shards_.back(), 1, {k, 3});
    }
  }
  const fs::path& Shard(int k) const { return shards_[static_cast<size_t>(k)]; }
  // The message of merging the three shards into a fresh directory, which must stay absent.
  std::string Refusal() const {
    const fs::path out = Dir("merge_out");
    try {
      MergeShards({Shard(0), Shard(1), Shard(2)}, out);
    } catch (const config::InputError& e) {
      EXPECT_FALSE(fs::exists(out));
      return e.what();
    }
    return "";
  }
  void Replace(int shard, const std::string& file, const std::string& from, const std::string& to) const {
    const fs::path p = Shard(shard) / file;
    std::string text = Slurp(p);
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " in " << text;
    text.replace(at, from.size(), to);
    std::ofstream(p, std::ios::trunc) << text;
  }
  SweepDefinition s_;
  std::vector<fs::path> shards_;
};

TEST_F(MergeInputs, ShardIndexAndCountOutOfBounds) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"\"index\": 1", "\"index\": 5"}, {"\"index\": 1", "\"index\": -1"}, {"\"count\": 3", "\"count\": 0"},
      {"\"count\": 3", "\"count\": -1"}, {"\"index\": 1", "\"index\": 1.5"}, {"\"index\": 1", "\"index\": \"1\""},
      {"\"count\": 3", "\"count\": 99999999999999999999"}};
  for (const auto& [from, to] : cases) {
    const std::string manifest = Slurp(Shard(1) / kManifestName);
    Replace(1, kManifestName, from, to);
    const std::string message = Refusal();
    EXPECT_NE(message.find((Shard(1) / kManifestName).string() + ": shard."), std::string::npos) << to << ": " << message;
    std::ofstream(Shard(1) / kManifestName, std::ios::trunc) << manifest;
  }
  EXPECT_EQ(Refusal(), "");  // restored, the merge works
}

TEST_F(MergeInputs, EveryManifestFieldIsChecked) {
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"\"shard_runs\": 6", "\"shard_runs\": 9", "shard_runs: 9 is not the 6 runs"},
      {"\"runs\": 20", "\"runs\": 0", "runs: 0 is below 1"},
      {"\"complete\": true", "\"complete\": 1", "complete: expected true or false"},
      {"\"methods\": [", "\"surprise\": 1, \"methods\": [", "surprise: unknown field"},
      {"\"sweep_hash\": \"", "\"sweep_hash\": \"zz", "sweep_hash: expected 16 hexadecimal digits"},
  };
  for (const auto& [from, to, want] : cases) {
    const std::string manifest = Slurp(Shard(2) / kManifestName);
    Replace(2, kManifestName, from, to);
    const std::string message = Refusal();
    EXPECT_NE(message.find(want), std::string::npos) << to << ": " << message;
    std::ofstream(Shard(2) / kManifestName, std::ios::trunc) << manifest;
  }
}

TEST_F(MergeInputs, ColumnsMayNotRepeatOrTakeAFixedColumnsName) {
  Replace(0, kManifestName, "\"sample\",", "\"reach_time\",");
  EXPECT_NE(Refusal().find("columns: 'reach_time' is there twice, or a fixed column's name"), std::string::npos);
}

// Numbers the check accepts are read as the check reads them: a subnormal (std::stod
// throws on it) and a NaN give a summary, the NaN left out of the quantiles.
TEST_F(MergeInputs, EveryNumberTheCheckAcceptsSummarises) {
  const std::optional<SweepManifest> m = ReadManifest(Shard(0));
  ResultsTable t = ReadCheckedResults(Shard(0), *m);
  const size_t clearance = t.Column("min_clearance");
  t.rows[0][clearance] = "1e-310";
  t.rows[1][clearance] = "nan";
  t.rows[2][clearance] = "inf";
  const ResultsTable checked = CheckResults(t, *m, "results.csv");
  nlohmann::ordered_json summary;
  EXPECT_NO_THROW(summary = Summarize(*m, checked));
  EXPECT_EQ(summary["all"]["min_clearance_m"]["count"].get<int>(), 5);  // 7 rows, nan and inf left out
}

// A header that differs names its first differing column; one without the per-limit
// columns is an older testbed's.
TEST_F(MergeInputs, AnotherHeaderNamesItsFirstDifferingColumn) {
  // The results as an older testbed wrote them: without the limit_* columns, in every line
  // (this sweep's cells hold no commas).
  std::istringstream lines(Slurp(Shard(1) / kResultsName));
  std::string older, line;
  std::vector<bool> limit;
  while (std::getline(lines, line)) {
    std::vector<std::string> cells;
    std::istringstream split(line);
    for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (limit.empty()) {
      for (const std::string& c : cells) limit.push_back(c.rfind("limit_", 0) == 0);
    }
    std::string kept;
    for (size_t k = 0; k < cells.size(); ++k) {
      if (!limit[k]) kept += (kept.empty() && k == 0 ? "" : ",") + cells[k];
    }
    older += kept + "\n";
  }
  std::ofstream(Shard(1) / kResultsName, std::ios::trunc) << older;
  EXPECT_NE(Refusal().find("another header than this sweep's: column "), std::string::npos) << Refusal();
  EXPECT_NE(Refusal().find("where this sweep's results have 'limit_a_steps' (no per-limit columns: written by an "
                           "older testbed; run the sweep again into a new --out)"),
            std::string::npos)
      << Refusal();
}

TEST_F(MergeInputs, ResultsAndTimingsAreChecked) {
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases = {
      {kResultsName, ",collision,\n", ",maybe,\n", "column 'outcome': 'maybe' is not an outcome"},
      {kResultsName, "\n1,ppf,", "\n1,ghost,", "column 'method': 'ghost' is none of the sweep's methods"},
      {kResultsName, "\n1,", "\n4,", "index '4' where the shard's row of run 1 belongs"},
      {kResultsName, ",false,", ",maybe,", "is not true or false"},
      {kTimingsName, "\n1,", "\n1,-", "is not a finite number >= 0"},
      {kTimingsName, "\n1,", "\n2,", "run 2 is not the shard's next run"},
  };
  for (const auto& [file, from, to, want] : cases) {
    const std::string text = Slurp(Shard(1) / file);
    Replace(1, file, from, to);
    const std::string message = Refusal();
    EXPECT_NE(message.find((Shard(1) / file).string() + ":"), std::string::npos) << to << ": " << message;
    EXPECT_NE(message.find(want), std::string::npos) << to << ": " << message;
    std::ofstream(Shard(1) / file, std::ios::trunc) << text;
  }
  CutResults(Shard(0), 0);  // a complete shard with only its header
  EXPECT_NE(Refusal().find("0 rows where the shard has 7"), std::string::npos);
}

}  // namespace
}  // namespace testbed::sweep
