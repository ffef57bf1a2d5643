// Paper-style figures of runs, drawn by gnuplot (Debian's gnuplot-nox): the route (robot
// and obstacle paths, start, goal, obstacles and the robot's outline at the first contact,
// time marks), x(t) and y(t), θ/v/φ(t) and a/ω(t) with their limits, and the clearance
// over time, in the formats output.plots asks for. One run, or several overlaid (the two
// plants of `testbed compare`). Each figure's gnuplot script and data stay beside it.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation.h"
#include "scene/scene.h"

namespace testbed::outputs {

// One run to draw, with its legend label (e.g. the plant).
struct PlotRun {
  std::string label;
  const engine::RunResult* result = nullptr;
};

// The figures' base names, in the order they are drawn: route, position (x, y vs t),
// state (θ, v, φ vs t), input (a, ω vs t), clearance (vs t).
const std::vector<std::string>& PlotNames();

// Each figure's gnuplot program (name, text), drawing NAME.<format> for every format of
// the scene's output.plots from data files in its own directory (paths relative to it).
// Exposed for tests.
std::vector<std::pair<std::string, std::string>> PlotScripts(const scene::Scene& scene,
                                                              const std::vector<PlotRun>& runs);

// Writes every figure of PlotNames() in every format, with its NAME.gp and the *.dat
// files, into `dir` (created if needed) and returns their paths. gnuplot runs in a scratch
// directory made inside `dir`; the files are moved into place only when every figure was
// written whole, so `dir` gets all of them or none. PDFs carry a fixed creation date (the
// same bytes every time). Throws std::invalid_argument for no runs and std::runtime_error
// when gnuplot is missing or fails (naming the command, its exit status and its first
// error line).
// The names of the files WritePlots writes for these runs (in `dir`).
std::vector<std::string> PlotFileNames(const scene::Scene& scene, const std::vector<PlotRun>& runs);

std::vector<std::filesystem::path> WritePlots(const scene::Scene& scene, const std::vector<PlotRun>& runs,
                                              const std::filesystem::path& dir);

}  // namespace testbed::outputs
