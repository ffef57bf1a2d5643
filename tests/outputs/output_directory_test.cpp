// OutputDirectory: a run replaces only a directory the testbed marked; it never writes
// into, moves or deletes what it did not make, wherever a mark, a hidden sibling or
// another process points it.
#include "outputs/output_directory.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_issue.h"
#include "tests/test_files.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;
using testing_files::Slurp;

const std::vector<std::string> kWrites = {"metrics.json", "trajectory.csv", "plots", "frames"};

fs::path Scratch(const std::string& name) { return testing_files::FreshDir("outdir", name, true); }

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

fs::path StagingOf(const fs::path& dir) {
  return dir.parent_path() / ("." + dir.filename().string() + ".testbed-staging");
}

fs::path AsideOf(const fs::path& dir) { return dir.parent_path() / ("." + dir.filename().string() + ".testbed-old"); }

// A directory as a committed run leaves it, with `files` written.
void CommitRun(const fs::path& out, const std::vector<std::string>& files, const std::string& text = "old",
               const std::vector<std::string>& writes = kWrites) {
  OutputDirectory dir = OutputDirectory::Claim(out, writes);
  for (const std::string& f : files) Write(dir.staging() / f, text);
  EXPECT_EQ(dir.Commit(), "");
}

// The message of the InputError `claim` throws ("" when it throws none).
template <class F>
std::string Refusal(F&& claim) {
  try {
    claim();
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

std::string ClaimRefusal(const fs::path& out, const std::vector<std::string>& writes = kWrites) {
  return Refusal([&] { OutputDirectory::Claim(out, writes); });
}

TEST(OutputDirectory, AFreshDirectoryGetsTheOutputsAndTheMark) {
  const fs::path out = Scratch("fresh") / "run";
  OutputDirectory dir = OutputDirectory::Claim(out, kWrites);
  EXPECT_FALSE(fs::exists(out));  // nothing in place until the commit
  Write(dir.staging() / "metrics.json", "{}");
  Write(dir.staging() / "plots" / "route.svg", "<svg/>");
  EXPECT_EQ(dir.Shown(dir.staging() / "plots" / "route.svg"), out / "plots" / "route.svg");
  EXPECT_EQ(dir.Commit(), "");
  EXPECT_EQ(Slurp(out / "metrics.json"), "{}");
  const std::string mark = Slurp(out / kOutputMark);
  EXPECT_NE(mark.find("\nmetrics.json\n"), std::string::npos) << mark;
  EXPECT_NE(mark.find("\nplots/route.svg\n"), std::string::npos) << mark;
  EXPECT_NE(mark.find("\nplots\n"), std::string::npos) << mark;
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  EXPECT_FALSE(fs::exists(out / ".testbed-staging"));  // the staging marker went with the staging
}

TEST(OutputDirectory, ASecondRunReplacesTheFirstWhole) {
  const fs::path out = Scratch("replace") / "run";
  CommitRun(out, {"trajectory.csv", "frames/frame_000001.png"});
  OutputDirectory second = OutputDirectory::Claim(out, kWrites);
  Write(second.staging() / "metrics.json", "new");
  EXPECT_EQ(second.Commit(), "");
  EXPECT_EQ(Slurp(out / "metrics.json"), "new");
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));  // no stale file beside the new ones
  EXPECT_FALSE(fs::exists(out / "frames"));
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  EXPECT_FALSE(fs::exists(out / ".testbed-previous"));
}

TEST(OutputDirectory, AnUncommittedRunLeavesTheOldOutputs) {
  const fs::path out = Scratch("failed") / "run";
  CommitRun(out, {"metrics.json"});
  {
    OutputDirectory failed = OutputDirectory::Claim(out, kWrites);
    Write(failed.staging() / "metrics.json", "half");
  }  // e.g. ffmpeg failed: no commit
  EXPECT_EQ(Slurp(out / "metrics.json"), "old");
  EXPECT_FALSE(fs::exists(StagingOf(out)));
}

TEST(OutputDirectory, RefusesADirectoryItDidNotMake) {
  const fs::path out = Scratch("foreign") / "mine";
  Write(out / "thesis.tex", "precious");
  EXPECT_NE(ClaimRefusal(out).find("not empty and was not written by the testbed"), std::string::npos);
  EXPECT_EQ(Slurp(out / "thesis.tex"), "precious");
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  // A file is no directory; an empty directory is fine.
  Write(out.parent_path() / "file", "x");
  EXPECT_NE(ClaimRefusal(out.parent_path() / "file").find("exists and is not a directory"), std::string::npos);
  fs::create_directories(out.parent_path() / "empty");
  EXPECT_NO_THROW(OutputDirectory::Claim(out.parent_path() / "empty", kWrites));
}

// Item 1 of the reliability issue: a crafted mark must not reach outside the directory.
TEST(OutputDirectory, AMarkThatNamesAnythingOutsideIsRefusedBeforeAnythingIsDeleted) {
  const fs::path base = Scratch("crafted");
  Write(base / "victim.txt", "precious");
  Write(base / "elsewhere" / "x.png", "precious");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"../victim.txt", "a '..' component"},
      {(base / "victim.txt").string(), "an absolute path"},
      {"a/../../victim.txt", "a '..' component"},
      {"./metrics.json", "a '.' component"},
      {"frames/x.png", "'frames' is a symbolic link"},
      {"", "an empty line"},
      {"/", "an absolute path"},
      {"plots//x", "an empty component"},
      {"notes.txt/x", "'notes.txt' is not a directory"},
  };
  for (const auto& [line, problem] : cases) {
    const fs::path out = base / "o";
    fs::remove_all(out);
    Write(out / "metrics.json", "old");
    Write(out / "notes.txt", "theirs");
    fs::create_directory_symlink(base / "elsewhere", out / "frames");
    Write(out / kOutputMark, "#\nmetrics.json\n" + line + "\n");
    const std::string message = ClaimRefusal(out);
    EXPECT_NE(message.find((out / kOutputMark).string() + ":3: "), std::string::npos) << line << ": " << message;
    EXPECT_NE(message.find(problem), std::string::npos) << line << ": " << message;
    EXPECT_NE(message.find("nothing was deleted"), std::string::npos) << message;
    EXPECT_EQ(Slurp(base / "victim.txt"), "precious") << line;
    EXPECT_EQ(Slurp(base / "elsewhere" / "x.png"), "precious") << line;
    EXPECT_EQ(Slurp(out / "metrics.json"), "old") << line;  // not even a listed file
    EXPECT_FALSE(fs::exists(StagingOf(out))) << line;
  }
}

TEST(OutputDirectory, AMarkThatIsNoRegularFileIsRefused) {
  const fs::path base = Scratch("markfile");
  Write(base / "real", "metrics.json\n");
  const fs::path linked = base / "linked";
  Write(linked / "metrics.json", "old");
  fs::create_symlink(base / "real", linked / kOutputMark);
  EXPECT_NE(ClaimRefusal(linked).find("cannot be read"), std::string::npos);
  const fs::path fifo = base / "fifo";
  fs::create_directories(fifo);
  ASSERT_EQ(mkfifo((fifo / kOutputMark).c_str(), 0600), 0);
  EXPECT_NE(ClaimRefusal(fifo).find("is not a regular file"), std::string::npos);  // and did not block
  const fs::path huge = base / "huge";
  Write(huge / kOutputMark, std::string(kMaxMarkBytes + 1, '#'));
  EXPECT_NE(ClaimRefusal(huge).find("holds more than 64 MiB"), std::string::npos);
  EXPECT_EQ(Slurp(linked / "metrics.json"), "old");
}

TEST(OutputDirectory, DeletionNeverFollowsALinkTheMarkLists) {
  const fs::path base = Scratch("links");
  Write(base / "target.txt", "precious");
  const fs::path out = base / "o";
  CommitRun(out, {"metrics.json"});
  fs::create_symlink(base / "target.txt", out / "trajectory.csv");  // at a path a run writes
  Write(out / kOutputMark, Slurp(out / kOutputMark) + "trajectory.csv\n");
  // Listed, but a link is never the testbed's: it is an entry in the way.
  EXPECT_NE(ClaimRefusal(out).find("'trajectory.csv' there"), std::string::npos);
  EXPECT_EQ(Slurp(base / "target.txt"), "precious");
  EXPECT_TRUE(fs::is_symlink(out / "trajectory.csv"));
  // At a path the run does not write it stays where it is, and so does what it names.
  fs::rename(out / "trajectory.csv", out / "link.csv");
  Write(out / kOutputMark, Slurp(out / kOutputMark) + "link.csv\n");
  CommitRun(out, {"metrics.json"}, "new");
  EXPECT_TRUE(fs::is_symlink(out / "link.csv"));
  EXPECT_EQ(Slurp(base / "target.txt"), "precious");
}

// Item 2: a hidden sibling is the testbed's only if its marker names this directory.
TEST(OutputDirectory, AHiddenSiblingIsRemovedOnlyWhenItsMarkerNamesThisDirectory) {
  const fs::path base = Scratch("siblings");
  const fs::path out = base / "a";
  CommitRun(out, {"metrics.json"});
  // A user's directory at the staging name, even one an older testbed marked as its output.
  Write(StagingOf(out) / "thesis.tex", "precious");
  Write(StagingOf(out) / kOutputMark, "# testbed\nthesis.tex\n");
  EXPECT_NE(ClaimRefusal(out).find("is not the testbed's; move it away"), std::string::npos);
  // A marker naming another directory is no better.
  Write(StagingOf(out) / ".testbed-staging", "b\n");
  EXPECT_NE(ClaimRefusal(out).find("is not the testbed's; move it away"), std::string::npos);
  Write(StagingOf(out) / ".testbed-previous", "b\n");
  EXPECT_NE(ClaimRefusal(out).find("is not the testbed's; move it away"), std::string::npos);
  EXPECT_EQ(Slurp(StagingOf(out) / "thesis.tex"), "precious");
  fs::remove_all(StagingOf(out));
  // The same at the rename fallback's name.
  Write(AsideOf(out) / "thesis.tex", "precious");
  EXPECT_NE(ClaimRefusal(out).find("is not the testbed's; move it away"), std::string::npos);
  EXPECT_EQ(Slurp(AsideOf(out) / "thesis.tex"), "precious");
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  // A file there is in the way too.
  fs::remove_all(AsideOf(out));
  Write(StagingOf(out), "a file");
  EXPECT_NE(ClaimRefusal(out).find("is not the testbed's; move it away"), std::string::npos);
  EXPECT_EQ(Slurp(StagingOf(out)), "a file");
}

TEST(OutputDirectory, NamesOfTheHiddenSiblingsAreNoOutputDirectories) {
  const fs::path base = Scratch("names");
  for (const std::string name : {".a.testbed-staging", ".a.testbed-old", ".hidden", "a.testbed-staging", "b.testbed-old"}) {
    const std::string message = ClaimRefusal(base / name);
    EXPECT_NE(message.find("cannot be used: its name"), std::string::npos) << name << ": " << message;
    EXPECT_FALSE(fs::exists(base / name)) << name;
    EXPECT_FALSE(fs::exists(StagingOf(base / name))) << name;
  }
  EXPECT_NE(ClaimRefusal(base / std::string(239, 'n')).find("at most 238"), std::string::npos);
  EXPECT_NO_THROW(OutputDirectory::Claim(base / std::string(238, 'n'), kWrites));
}

// A kill between the staging's mkdir and its marker leaves it empty and unmarked: no one's,
// removed (rmdir removes nothing else), so that it blocks no later run.
TEST(OutputDirectory, AnEmptyUnmarkedStagingIsNoOnesAndRemoved) {
  const fs::path out = Scratch("empty_staging") / "run";
  fs::create_directories(StagingOf(out));
  OutputDirectory dir = OutputDirectory::Claim(out, kWrites);
  Write(dir.staging() / "metrics.json", "new");
  EXPECT_EQ(dir.Commit(), "");
  EXPECT_EQ(Slurp(out / "metrics.json"), "new");
}

// A kill after the previous marker went into an empty directory without a mark (before
// the swap) leaves only that marker: the directory is still the user's empty one.
TEST(OutputDirectory, AStrayMarkerInAnUnmarkedDirectoryIsCleared) {
  const fs::path out = Scratch("stray_marker") / "run";
  Write(out / ".testbed-previous", "run\n");
  {
    OutputDirectory dir = OutputDirectory::Claim(out, kWrites);
    EXPECT_FALSE(fs::exists(out / ".testbed-previous"));
  }
  Write(out / ".testbed-previous", "other\n");  // naming another directory: not this one's marker
  EXPECT_NE(ClaimRefusal(out).find("not empty and was not written by the testbed"), std::string::npos);
  EXPECT_EQ(Slurp(out / ".testbed-previous"), "other\n");
}

TEST(OutputDirectory, RemovesTheStagingOfAKilledRun) {
  const fs::path out = Scratch("killed") / "run";
  const fs::path staging = StagingOf(out);
  Write(staging / ".testbed-staging", "run\n");
  Write(staging / "frames" / "frame_000001.png", "half");
  OutputDirectory dir = OutputDirectory::Claim(out, kWrites);
  EXPECT_FALSE(fs::exists(staging / "frames"));
  dir.Commit();
  EXPECT_FALSE(fs::exists(out / "frames"));
}

// A kill after the swap, before the old outputs were cleared: the old directory, at the
// staging name, still holds a file of the user's, which goes back to its place.
TEST(OutputDirectory, PutsBackWhatAKillDuringTheSwapLeft) {
  const fs::path out = Scratch("swap") / "run";
  CommitRun(out, {"metrics.json"}, "new");
  Write(out / ".testbed-staging", "run\n");  // the new outputs kept the staging's marker
  const fs::path previous = StagingOf(out);
  Write(previous / "metrics.json", "old");
  Write(previous / "frames" / "frame_000001.png", "old");
  Write(previous / "notes.txt", "mine");
  Write(previous / kOutputMark, "# testbed\nframes\nframes/frame_000001.png\nmetrics.json\n");
  Write(previous / ".testbed-previous", "run\n");
  OutputDirectory dir = OutputDirectory::Claim(out, kWrites);
  EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
  EXPECT_EQ(Slurp(out / "metrics.json"), "new");
  EXPECT_FALSE(fs::exists(out / ".testbed-staging"));
  EXPECT_FALSE(fs::exists(previous / "metrics.json"));
  EXPECT_FALSE(fs::exists(previous / "frames"));
  // Killed with no new outputs in place (the fallback's rename): the old directory goes back whole.
  const fs::path out2 = out.parent_path() / "run2";
  Write(AsideOf(out2) / "metrics.json", "old");
  Write(AsideOf(out2) / kOutputMark, "# testbed\nmetrics.json\n");
  Write(AsideOf(out2) / ".testbed-previous", "run2\n");
  OutputDirectory dir2 = OutputDirectory::Claim(out2, kWrites);
  EXPECT_EQ(Slurp(out2 / "metrics.json"), "old");
  EXPECT_FALSE(fs::exists(AsideOf(out2)));
  EXPECT_FALSE(fs::exists(out2 / ".testbed-previous"));
}

// A file of the user's that cannot go back (something took its place) keeps its previous
// outputs marked, so that a later claim, once the place is free, puts it back.
TEST(OutputDirectory, WhatCannotGoBackStaysMarkedForTheNextClaim) {
  const fs::path out = Scratch("cannot_go_back") / "run";
  CommitRun(out, {"metrics.json"}, "new");
  Write(out / "notes.txt", "in the way");
  const fs::path previous = StagingOf(out);
  Write(previous / "notes.txt", "mine");
  Write(previous / kOutputMark, "# testbed\nmetrics.json\n");
  Write(previous / ".testbed-previous", "run\n");
  EXPECT_NE(ClaimRefusal(out).find("cannot go back"), std::string::npos);
  EXPECT_EQ(Slurp(previous / "notes.txt"), "mine");
  EXPECT_EQ(Slurp(previous / ".testbed-previous"), "run\n");
  fs::rename(out / "notes.txt", out.parent_path() / "moved.txt");
  OutputDirectory dir = OutputDirectory::Claim(out, kWrites);
  EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
}

// Item 3: what the user added stays at its path, run after run.
TEST(OutputDirectory, KeepsEveryUnlistedEntryAtItsPath) {
  const fs::path out = Scratch("added") / "run";
  CommitRun(out, {"metrics.json", "kinematic/metrics.json"}, "old", {"metrics.json", "kinematic"});
  Write(out / "notes.txt", "mine");
  Write(out / "analysis" / "fit.py", "mine too");
  Write(out / "kinematic" / "remarks.txt", "in a directory the testbed made");
  for (int k = 0; k < 3; ++k) {
    OutputDirectory next = OutputDirectory::Claim(out, kWrites);
    Write(next.staging() / "metrics.json", "new " + std::to_string(k));
    EXPECT_EQ(next.Commit(), "");
    EXPECT_EQ(Slurp(out / "metrics.json"), "new " + std::to_string(k));
    EXPECT_EQ(Slurp(out / "notes.txt"), "mine");
    EXPECT_EQ(Slurp(out / "analysis" / "fit.py"), "mine too");
    EXPECT_EQ(Slurp(out / "kinematic" / "remarks.txt"), "in a directory the testbed made");
    EXPECT_FALSE(fs::exists(out / "kinematic" / "metrics.json"));
    EXPECT_FALSE(fs::exists(StagingOf(out)));
  }
}

TEST(OutputDirectory, AnUnlistedEntryWhereTheRunWritesIsRefusedAtTheClaim) {
  const fs::path out = Scratch("conflict") / "run";
  CommitRun(out, {"metrics.json", "plots/route.svg"});
  Write(out / "frames" / "mine.png", "mine");
  EXPECT_NE(ClaimRefusal(out).find((out / "frames").string() + "' is not the testbed's"), std::string::npos);
  fs::remove_all(out / "frames");
  Write(out / "plots" / "mine.svg", "mine");
  EXPECT_NE(ClaimRefusal(out).find((out / "plots" / "mine.svg").string() + "' is not the testbed's"),
            std::string::npos);
  EXPECT_EQ(Slurp(out / "plots" / "mine.svg"), "mine");
  EXPECT_EQ(Slurp(out / "metrics.json"), "old");
  EXPECT_FALSE(fs::exists(StagingOf(out)));
  // A run that does not write plots/ leaves it be.
  OutputDirectory other = OutputDirectory::Claim(out, {"metrics.json"});
  Write(other.staging() / "metrics.json", "other");
  EXPECT_EQ(other.Commit(), "");
  EXPECT_EQ(Slurp(out / "plots" / "mine.svg"), "mine");
}

// Item 7: one writer at a time.
TEST(OutputDirectory, ASecondClaimWhileTheFirstWritesIsRefused) {
  const fs::path out = Scratch("busy") / "run";
  CommitRun(out, {"metrics.json"});
  {
    OutputDirectory first = OutputDirectory::Claim(out, kWrites);
    EXPECT_NE(ClaimRefusal(out).find("another run is writing '" + out.string() + "'"), std::string::npos);
    Write(first.staging() / "metrics.json", "first");
    EXPECT_EQ(first.Commit(), "");
  }
  EXPECT_EQ(Slurp(out / "metrics.json"), "first");
  EXPECT_NO_THROW(OutputDirectory::Claim(out, kWrites));
}

TEST(OutputDirectory, WritingAnUndeclaredNameIsABug) {
  const fs::path out = Scratch("undeclared") / "run";
  OutputDirectory dir = OutputDirectory::Claim(out, {"metrics.json"});
  Write(dir.staging() / "video.mp4", "x");
  EXPECT_THROW(dir.Commit(), std::logic_error);
}

TEST(OutputDirectory, PathsItCannotUse) {
  const fs::path base = Scratch("paths");
  EXPECT_EQ(OutputDirectory::Claim(base.string() + "/run/", kWrites).staging(), base / ".run.testbed-staging");
  EXPECT_NE(ClaimRefusal("/").find("root directory"), std::string::npos);
  Write(base / "file", "x");
  EXPECT_NE(ClaimRefusal(base / "file" / "sub").find("'" + (base / "file").string() + "' is not a directory"),
            std::string::npos);
  fs::create_symlink(base / "nowhere", base / "dangling");
  EXPECT_NE(ClaimRefusal(base / "dangling").find("is a symbolic link"), std::string::npos);
  fs::create_directories(base / "real");
  fs::create_directory_symlink(base / "real", base / "linked");
  EXPECT_NE(ClaimRefusal(base / "linked").find("is a symbolic link"), std::string::npos);
  EXPECT_NE(ClaimRefusal(base / "dangling" / "sub").find("is a symbolic link to nothing"), std::string::npos);
  EXPECT_FALSE(fs::exists(base / "nowhere"));
}

}  // namespace
}  // namespace testbed::outputs
