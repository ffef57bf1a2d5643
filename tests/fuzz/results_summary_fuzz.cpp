// libFuzzer target on what reads a results directory back: any bytes as results.csv of
// tests/fuzz/results-sweep.yaml's sweep (its manifest finished or not) are either refused
// by the check against sweep.json (config::InputError, naming the file and line) or give a
// summary, its printed table and the data and scripts of every summary figure. Anything
// else escaping is a bug, and so is a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/config_issue.h"
#include "sweep/results_check.h"
#include "sweep/sweep_loader.h"
#include "sweep/sweep_plots.h"
#include "sweep/sweep_summary.h"

namespace {

const testbed::sweep::SweepManifest& Manifest() {
  static const testbed::sweep::SweepManifest m = testbed::sweep::ManifestOf(
      testbed::sweep::LoadSweep(std::string(TESTBED_SOURCE_DIR) + "/tests/fuzz/results-sweep.yaml"), {0, 1});
  return m;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool complete : {false, true}) {
    testbed::sweep::SweepManifest manifest = Manifest();
    manifest.complete = complete;
    try {
      const testbed::sweep::ResultsTable table = testbed::sweep::CheckResults(
          testbed::sweep::ParseResults(text, "results.csv"), manifest, "results.csv");
      const nlohmann::ordered_json summary = testbed::sweep::Summarize(manifest, table);
      testbed::sweep::SummaryText(summary);
      testbed::sweep::SweepFigures(manifest, table);
    } catch (const testbed::config::InputError&) {
      // refused with its place: what bad input must get
    }
  }
  return 0;
}
