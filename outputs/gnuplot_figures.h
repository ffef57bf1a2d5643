// Figures drawn by gnuplot (Debian's gnuplot-nox) from scripts and data files that stay
// beside them: one scratch directory, one gnuplot process for all scripts (in UTC and the
// C locale), every figure checked to be whole (gnuplot exits 0 on a full disk), PDFs given
// a fixed creation date (the same bytes every time, in every time zone), and the files
// moved into place all or none. Used by a
// run's plots and a sweep's summary figures.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "scene/plot_output_config.h"

namespace testbed::outputs {

// A figure's size and formats as its script's loop over terminals needs them.
struct FigureFrame {
  std::string name;    // the base name: NAME.gp draws NAME.<format>
  std::string of;      // what it shows, for the script's comment ("scene 'head-on'")
  int width = 1000;    // px (PDF: width / 100 inches)
  int height = 800;    // px
  double font_size = 10.0;  // pt
  std::vector<scene::PlotFormat> formats;
};

// The script: a loop over the formats, each with its terminal and output, around `body`.
std::string FigureScript(const FigureFrame& frame, const std::string& body);

struct FigureSet {
  std::vector<std::pair<std::string, std::string>> data;     // file name, text
  std::vector<std::pair<std::string, std::string>> scripts;  // figure name, script (NAME.gp)
  std::vector<scene::PlotFormat> formats;                  // each script draws NAME.<format> for each
};

// The files WriteFigures writes for `set`, in the order it moves them into place: the data,
// the scripts, then the figures.
std::vector<std::string> FigureFileNames(const FigureSet& set);

// Writes the data, the scripts and the figures into `dir` (created if needed), gnuplot
// working in a scratch directory of its own made inside `dir`; returns their paths. Throws std::runtime_error when gnuplot is missing or fails (naming the
// command, its exit status and its last message) or a figure is not written whole.
std::vector<std::filesystem::path> WriteFigures(const FigureSet& set, const std::filesystem::path& dir);

// gnuplot string literal in single quotes (a quote doubled).
std::string GnuplotQuoted(const std::string& s);

// `s` with gnuplot's enhanced-text specials escaped, so that names print as written.
std::string GnuplotPlain(const std::string& s);

}  // namespace testbed::outputs
