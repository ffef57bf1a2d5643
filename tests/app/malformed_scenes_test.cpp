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

#include "tests/test_files.h"

namespace {

namespace fs = std::filesystem;

struct Case {
  std::string id, key, message, yaml;
  int line = 0, column = 0;
};

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The place of the single '@' (removed) in the text.
void Locate(Case* c) {
  const size_t at = c->yaml.find('@');
  ASSERT_NE(at, std::string::npos) << c->id;
  c->line = 1 + static_cast<int>(std::count(c->yaml.begin(), c->yaml.begin() + static_cast<long>(at), '\n'));
  const size_t line_start = c->yaml.rfind('\n', at);
  c->column = static_cast<int>(at - (line_start == std::string::npos ? 0 : line_start + 1)) + 1;
  c->yaml.erase(at, 1);
}

std::vector<Case> Corpus() {
  std::ifstream in(std::string(TESTBED_SOURCE_DIR) + "/tests/scenes/malformed_scenes.txt");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      std::istringstream fields(line.substr(3));
      Case c;
      std::getline(fields, c.id, '|');
      std::getline(fields, c.key, '|');
      std::getline(fields, c.message);
      c.id = Trim(c.id);
      c.key = Trim(c.key);
      c.message = Trim(c.message);
      cases.push_back(c);
    } else if (!cases.empty()) {
      cases.back().yaml += line + "\n";
    }
  }
  for (Case& c : cases) Locate(&c);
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
    std::ofstream(scene) << c.yaml;
    const Result r = RunTestbed(dir, scene.string());
    const std::string place = scene.string() + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) +
                              ": " + c.key + ": ";
    EXPECT_EQ(r.code, 2) << c.id << ":\n" << c.yaml << r.out;
    EXPECT_NE(r.out.find(place), std::string::npos) << c.id << ": wanted " << place << "\n" << c.yaml << r.out;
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
