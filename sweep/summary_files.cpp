#include "sweep/summary_files.h"

#include "common/atomic_file.h"
#include "sweep/results_check.h"
#include "sweep/sweep_plots.h"
#include "sweep/sweep_summary.h"

namespace testbed::sweep {

nlohmann::ordered_json WriteSummaryFiles(const SweepManifest& manifest, const std::filesystem::path& dir, bool plots) {
  const ResultsTable table = ReadCheckedResults(dir, manifest);
  nlohmann::ordered_json summary = Summarize(manifest, table);
  common::WriteFileAtomically(dir / kSummaryName, summary.dump(2) + "\n");
  if (plots) WriteSweepPlots(manifest, table, dir / kPlotsDirName);
  return summary;
}

}  // namespace testbed::sweep
