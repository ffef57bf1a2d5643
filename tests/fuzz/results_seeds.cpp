// Writes the seed inputs of the results.csv fuzz target into DIR: the results.csv of
// tests/fuzz/results-sweep.yaml (run here, in DIR/run), whole and cut after a few rows.
// tools/fuzz.sh calls it before fuzzing, so the seeds always have today's columns.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sweep/sweep_loader.h"
#include "sweep/sweep_runner.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: results_seeds DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path dir = argv[1];
  const testbed::sweep::SweepDefinition sweep =
      testbed::sweep::LoadSweep(std::string(TESTBED_SOURCE_DIR) + "/tests/fuzz/results-sweep.yaml");
  testbed::sweep::RunOptions options;
  options.out = dir / "run";
  options.threads = 2;
  testbed::sweep::RunSweep(sweep, options);
  std::ifstream in(options.out / testbed::sweep::kResultsName);
  std::stringstream text;
  text << in.rdbuf();
  const std::string results = text.str();
  std::ofstream(dir / "whole.csv") << results;
  size_t cut = 0;
  for (int line = 0; line < 6; ++line) cut = results.find('\n', cut) + 1;
  std::ofstream(dir / "first-rows.csv") << results.substr(0, cut);
  fs::remove_all(options.out);
  return 0;
}
