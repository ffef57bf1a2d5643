// The data files the figures of run_plots.h are drawn from: whitespace-separated columns
// for gnuplot, one file per kind, plus what the scripts need to know about them (the
// route's extent, the first contact). Numbers in their shortest round-trip form.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "outputs/run_plots.h"
#include "scene/scene.h"

namespace testbed::outputs {

struct Extent {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // m
};

struct FirstContact {
  double time = 0.0;  // s
  std::string obstacle;
};

struct PlotData {
  // (file name, text): run_K.dat (t x y θ v φ a_cmd ω_cmd a ω clearance a_nom ω_nom per
  // control step of run K: a_nom, ω_nom the nominal law's input before a safety filter,
  // = commanded without one; clearance NaN without obstacles; θ wrapped to (−π, π] unless
  // output.plots.unwrap_heading, with a θ = NaN row where it wraps), robot_K.dat (the
  // body's outline at the start, the end and, when there was one, the first contact:
  // index 0, 1, 2), collisions_K.dat
  // (first contact points of run K), obstacle_paths.dat (one block per obstacle),
  // obstacles_start.dat and obstacles_contact.dat (footprints at t = 0 and at run 0's
  // first contact), obstacle_marks.dat and robot_marks_K.dat (x y "time": the time marks
  // along the obstacles' paths, as run 0 saw them, and run K's path, at the same instants:
  // multiples of the largest step m·10ⁿ, m = 1, 2, 5, with at least 4 in the longest run;
  // none where a body moved less than 1 cm since its last mark),
  // obstacle_names.dat (x y "name" at t = 0).
  std::vector<std::pair<std::string, std::string>> files;
  // The text of the file `name` of `files`; std::logic_error when there is none.
  const std::string& File(const std::string& name) const;
  Extent route;  // the area the route shows: output.plots.region, else scene::ViewRegion's
  std::vector<std::optional<FirstContact>> contact;  // per run
};

PlotData MakePlotData(const scene::Scene& scene, const std::vector<PlotRun>& runs);

}  // namespace testbed::outputs
