// The malformed-scene corpus (tests/scenes/malformed_scenes.txt): every case makes
// `testbed run` exit 2 with FILE:LINE:COLUMN: KEY: MESSAGE at the marked place and write
// nothing, neither the output directory nor anything in the working directory. Plus
// scene "files" that are not files.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/test_corpus.h"
#include "tests/test_files.h"

namespace {

namespace fs = std::filesystem;

using Case = testbed::testing_files::CorpusCase;

std::vector<Case> Corpus() {
  std::vector<Case> cases =
      testbed::testing_files::ReadCorpus(std::string(TESTBED_SOURCE_DIR) + "/tests/scenes/malformed_scenes.txt");
  for (const Case& c : cases) EXPECT_GT(c.line, 0) << c.id << " has no '@'";
  return cases;
}

using Result = testbed::testing_files::CommandResult;

Result RunTestbed(const fs::path& cwd, const std::string& scene) {
  return testbed::testing_files::Capture("cd '" + cwd.string() + "' && " + TESTBED_CLI + " run '" + scene +
                                         "' --out '" + (cwd / "out").string() + "'");
}

// Everything in `dir` but the names given.
std::vector<std::string> Others(const fs::path& dir, const std::vector<std::string>& expected) {
  std::vector<std::string> others;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) others.push_back(name);
  }
  return others;
}

TEST(MalformedScenes, TheCorpusIsLarge) { EXPECT_GE(Corpus().size(), 100u); }

TEST(MalformedScenes, EachIsExitTwoAtItsPlaceWithNothingWritten) {
  const fs::path dir = testbed::testing_files::FreshDir("malformed", "corpus", true);
  for (const Case& c : Corpus()) {
    const fs::path scene = dir / (c.id + ".yaml");
    std::ofstream(scene) << c.text;
    const Result r = RunTestbed(dir, scene.string());
    const std::string place = scene.string() + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) +
                              ": " + c.key + ": ";
    EXPECT_EQ(r.code, 2) << c.id << ":\n" << c.text << r.out;
    EXPECT_NE(r.out.find(place), std::string::npos) << c.id << ": wanted " << place << "\n" << c.text << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.id << ": wanted " << c.message << "\n" << r.out;
    EXPECT_EQ(Others(dir, {scene.filename().string()}), std::vector<std::string>{}) << c.id << " wrote something";
    fs::remove(scene);
  }
}

TEST(MalformedScenes, FilesThatAreNotFiles) {
  const fs::path dir = testbed::testing_files::FreshDir("malformed", "files", true);
  const fs::path fifo = dir / "fifo.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  std::ofstream(dir / "empty.yaml");
  std::ofstream(dir / "binary.yaml") << std::string("\x00\x01\x02\xff\xfe", 5);
  fs::create_directory(dir / "folder.yaml");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir / "missing.yaml").string(), "no such file"},
      {(dir / "folder.yaml").string(), "is a directory"},
      {fifo.string(), "is not a regular file"},
      {"/dev/null", "is not a regular file"},
      {"/dev/zero", "is not a regular file"},
      {(dir / "empty.yaml").string(), "the scene is empty"},
      {(dir / "binary.yaml").string(), "must be a map of keys"},
  };
  for (const auto& [path, message] : cases) {
    const Result r = RunTestbed(dir, path);
    EXPECT_EQ(r.code, 2) << path << ": " << r.out;
    EXPECT_NE(r.out.find(path + ":1:1: "), std::string::npos) << path << ": " << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << path << ": " << r.out;
    EXPECT_EQ(Others(dir, {"fifo.yaml", "empty.yaml", "binary.yaml", "folder.yaml"}), std::vector<std::string>{})
        << path;
  }
}

}  // namespace
