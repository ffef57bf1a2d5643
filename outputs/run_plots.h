// Paper-style figures of runs, drawn by gnuplot (Debian's gnuplot-nox): the route (robot
// and obstacle paths, start, goal, obstacle outlines, collision points), x(t) and y(t),
// θ/v/φ(t) and a/ω(t), each as PNG and SVG. One run, or several overlaid (the two plants
// of `testbed compare`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/scene.h"
#include "engine/simulation.h"

namespace testbed::outputs {

// One run to draw, with its legend label (e.g. the plant).
struct PlotRun {
  std::string label;
  const engine::RunResult* result = nullptr;
};

// The figures' base names, in the order they are drawn: route, position (x, y vs t),
// state (θ, v, φ vs t), input (a, ω vs t).
const std::vector<std::string>& PlotNames();

// The gnuplot program that draws every figure in both formats from the data files
// route_<k>.dat (t x y θ v φ a ω of run k), obstacles.dat, outlines.dat and
// collisions.dat in the current directory. Exposed for tests.
std::string PlotScript(const engine::Scene& scene, const std::vector<PlotRun>& runs);

// Writes <name>.png and <name>.svg for every name of PlotNames() into `dir` (created if
// needed) and returns their paths. gnuplot runs in a scratch directory beside `dir`; the
// figures are moved into place only when it succeeded, so `dir` gets all of them or none.
// Throws std::invalid_argument for no runs and std::runtime_error when gnuplot is missing
// or fails (the message names the command, its exit status and its first error line).
std::vector<std::filesystem::path> WritePlots(const engine::Scene& scene, const std::vector<PlotRun>& runs,
                                              const std::filesystem::path& dir);

}  // namespace testbed::outputs
