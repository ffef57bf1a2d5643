// A sweep's summary figures, drawn by gnuplot from results.csv (outputs/gnuplot_figures.h;
// PNG, SVG and PDF, scripts and data beside them): the success rate over the first two
// grid keys per method (a heat map, when the grid has two keys), the success rate against
// the values of the group key with intervals (when there is one), the minimum clearance's
// empirical CDF per method, and the reach time's histogram per method.
#pragma once

#include <filesystem>
#include <vector>

#include "outputs/gnuplot_figures.h"
#include "sweep/results_table.h"
#include "sweep/sweep_manifest.h"

namespace testbed::sweep {

inline constexpr const char* kPlotsDirName = "plots";

// The figures' data and scripts, for any results table this sweep's manifest accepts
// (results_check.h): a figure with nothing to draw says so ("no run reached the goal",
// "no runs").
outputs::FigureSet SweepFigures(const SweepManifest& manifest, const ResultsTable& results);

// Draws the figures into `dir`; returns the files written.
std::vector<std::filesystem::path> WriteSweepPlots(const SweepManifest& manifest, const ResultsTable& results,
                                                   const std::filesystem::path& dir);

}  // namespace testbed::sweep
