// gnuplot figures of runs. See run_plots.h.
#include "outputs/run_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "common/atomic_file.h"
#include "common/subprocess.h"
#include "controllers/safety_filter_config.h"
#include "engine/obstacle_motion.h"
#include "outputs/gnuplot_figures.h"
#include "outputs/number_text.h"
#include "outputs/plot_data.h"

namespace testbed::outputs {

using engine::CollisionEvent;
using engine::ControlSample;
using engine::MotionStart;
using engine::RunResult;
using scene::Scene;
using scene::ShapeConfig;
using scene::ShapeType;

namespace {

namespace fs = std::filesystem;

// Distinct, colour-blind-safe line colours (Okabe–Ito), one per run.
constexpr const char* kRunColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00"};


// A number for a gnuplot script.
std::string Num(double v) { return NumberText(v); }

// The figure's script for the scene's plot settings; `body` draws.
std::string FigureScript(const Scene& scene, const std::string& name, int width, int height,
                         const std::string& body) {
  const scene::PlotOutputConfig& p = scene.output.plots;
  return outputs::FigureScript({name, "scene '" + scene.name + "'", width, height, p.font_size, p.formats}, body);
}

// The route's height for its width: the map's aspect ratio, plus room for the title and
// the key below (pixels).
int RouteHeight(const Extent& e, int width) {
  const double aspect = (e.y1 - e.y0) / std::max(e.x1 - e.x0, 1e-9);
  // Clamped as a double: a region of extreme aspect would overflow an int.
  return static_cast<int>(std::lround(std::clamp(0.8 * width * aspect + 220, 300.0, 8000.0)));
}

std::string RouteBody(const Scene& scene, const std::vector<PlotRun>& runs, const PlotData& data) {
  const Eigen::Vector2d start = scene.start.head<2>();
  const Eigen::Vector2d goal = scene.goal.position;
  const Extent& e = data.route;
  std::ostringstream p;
  // The key goes below the map so that it can never hide the goal or a collision.
  p << "  set size ratio -1\n  set key below horizontal maxrows 4\n"
    << "  set xrange [" << Num(e.x0) << ":" << Num(e.x1) << "]\n  set yrange [" << Num(e.y0) << ":" << Num(e.y1)
    << "]\n  set xlabel 'x (m)'\n  set ylabel 'y (m)'\n"
    << "  set title " << GnuplotQuoted(GnuplotPlain(scene.name) + ": route") << "\n"
    << "  set object 1 circle at " << Num(goal.x()) << "," << Num(goal.y()) << " size "
    << Num(scene.goal.tolerance) << " fs empty border lc rgb '#009E73'\n"
    << "  plot ";
  if (!scene.obstacles.empty()) {
    p << "'obstacles_start.dat' u 1:2 w l lw 1 lc rgb '#555555' title 'obstacles at t = 0', "
      << "for [j=0:" << scene.obstacles.size() - 1 << "] 'obstacle_paths.dat' index j u 1:2 w l dt 2 "
      << "lc rgb '#888888' title (j == 0 ? 'obstacle paths' : ''), "
      << "'obstacle_marks.dat' u 1:2 w p pt 1 ps 0.8 lc rgb '#888888' notitle, "
      // `noenhanced` after the offset: before it gnuplot ignores it, and `walker_a` prints
      // with a subscript a.
      << "'obstacle_marks.dat' u 1:2:3 w labels offset 0,0.8 font ',8' tc rgb '#666666' noenhanced notitle, "
      << "'obstacle_names.dat' u 1:2:3 w labels offset 0,-1 tc rgb '#333333' noenhanced notitle, ";
    if (data.contact.front()) {
      p << "'obstacles_contact.dat' u 1:2 w l lw 2 lc rgb '#CC0000' title "
        << GnuplotQuoted("obstacles at the first contact (t = " + Num(data.contact.front()->time) + " s)") << ", ";
    }
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    const std::string colour = kRunColours[k % 5];
    const std::string label = GnuplotPlain(runs[k].label);
    // The robot's time marks, at the obstacles' instants: who was where when (none for a
    // robot that stood still, whose empty file gnuplot would warn about).
    const std::string marks = "robot_marks_" + std::to_string(k) + ".dat";
    if (!data.File(marks).empty()) {
      p << "'" << marks << "' u 1:2 w p pt 7 ps 0.6 lc rgb '" << colour << "' notitle, '" << marks
        << "' u 1:2:3 w labels offset 0,-0.8 font ',8' tc rgb '" << colour << "' noenhanced notitle, ";
    }
    p << "'run_" << k << ".dat' u 2:3 w l lw 2 lc rgb '" << colour << "' title " << GnuplotQuoted("robot (" + label + ")")
      << ", 'robot_" << k << ".dat' index 0 u 1:2 w l lw 1 lc rgb '" << colour << "' title "
      << GnuplotQuoted("outline at start and end (" + label + ")") << ", 'robot_" << k << ".dat' index 1 u 1:2 w l lw 1 lc rgb '"
      << colour << "' notitle, ";
    if (data.contact[k]) {
      p << "'robot_" << k << ".dat' index 2 u 1:2 w l lw 2 dt 1 lc rgb '#CC0000' title "
        << GnuplotQuoted("outline at the first contact (" + label + ")") << ", 'collisions_" << k
        << ".dat' u 1:2 w p pt 2 ps 2.5 lw 2 lc rgb '" << colour << "' title " << GnuplotQuoted("contact point (" + label + ")")
        << ", ";
    }
  }
  p << "'+' u (" << Num(start.x()) << "):(" << Num(start.y())
    << ") every ::0::0 w p pt 7 ps 1.5 lc rgb 'black' title 'start', "
    << "'+' u (" << Num(goal.x()) << "):(" << Num(goal.y())
    << ") every ::0::0 w p pt 9 ps 1.8 lc rgb '#009E73' title 'goal'\n"
    << "  unset object 1\n";
  return p.str();
}

// How far past a ±limit line a panel's range reaches at least (a factor of the limit).
constexpr double kLimitMargin = 1.1;

// One panel of a time figure: run_K.dat's `column` for every run (and the commanded value
// dashed and the nominal law's dotted beside it), with ±`limit` as grey lines.
struct Panel {
  int column;
  std::string label;
  std::optional<double> limit;
  std::optional<int> commanded_column;
  std::optional<int> nominal_column = {};  // with a safety filter: what the law asked for
};

std::string PanelPlot(const std::vector<PlotRun>& runs, const Panel& panel) {
  std::ostringstream p;
  p << "  set ylabel " << GnuplotQuoted(panel.label) << "\n  set xlabel 't (s)'\n";
  // The range reaches at least 10% past ±limit, so that a signal held at its end-stop does
  // not hide the limit line under it; wider when the signal goes further.
  if (panel.limit) {
    p << "  set yrange [*<" << Num(-kLimitMargin * *panel.limit) << ":" << Num(kLimitMargin * *panel.limit) << "<*]\n";
  } else {
    p << "  set yrange [*:*]\n";
  }
  p << "  plot ";
  for (size_t k = 0; k < runs.size(); ++k) {
    const std::string colour = kRunColours[k % 5];
    const std::string label = GnuplotPlain(runs[k].label);
    if (k) p << ", ";
    p << "'run_" << k << ".dat' u 1:" << panel.column << " w l lw 1.5 lc rgb '" << colour << "' title "
      << GnuplotQuoted(panel.commanded_column ? "applied (" + label + ")" : label);
    if (panel.commanded_column) {
      p << ", 'run_" << k << ".dat' u 1:" << *panel.commanded_column << " w l lw 1 dt 2 lc rgb '" << colour
        << "' title " << GnuplotQuoted("commanded (" + label + ")");
    }
    if (panel.nominal_column) {
      p << ", 'run_" << k << ".dat' u 1:" << *panel.nominal_column << " w l lw 1 dt 3 lc rgb '" << colour
        << "' title " << GnuplotQuoted("nominal, before the filter (" + label + ")");
    }
  }
  if (panel.limit) {
    p << ", " << Num(*panel.limit) << " w l lw 1 dt 3 lc rgb '#777777' title 'limit', " << Num(-*panel.limit)
      << " w l lw 1 dt 3 lc rgb '#777777' notitle";
  }
  p << "\n";
  return p.str();
}

std::string TimeBody(const std::string& title, double duration, const std::vector<PlotRun>& runs,
                     const std::vector<Panel>& panels) {
  std::ostringstream p;
  p << "  set key outside right top vertical\n  set xrange [0:" << Num(duration) << "]\n"
    << "  set multiplot layout " << panels.size() << ",1 title " << GnuplotQuoted(title) << "\n";
  for (const Panel& panel : panels) p << PanelPlot(runs, panel);
  p << "  unset multiplot\n";
  return p.str();
}

// The clearance over time, the zero line (contact) and each run's first contact.
std::string ClearanceBody(const Scene& scene, const std::vector<PlotRun>& runs, const PlotData& data) {
  std::ostringstream p;
  p << "  set key outside right top vertical\n  set xrange [0:" << Num(scene.duration) << "]\n"
    << "  set title " << GnuplotQuoted(GnuplotPlain(scene.name) + ": clearance (planar; negative = penetration depth)") << "\n"
    << "  set xlabel 't (s)'\n  set ylabel 'least clearance over the obstacles (m)'\n";
  if (scene.obstacles.empty()) {
    // gnuplot refuses `plot NaN` ("all points y value undefined"): a line outside the frame.
    p << "  set label 1 'no obstacles' at graph 0.5, 0.5 center\n  plot [][0:1] -1 notitle\n  unset label 1\n";
    return p.str();
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    if (!data.contact[k]) continue;
    p << "  set arrow " << k + 1 << " from " << Num(data.contact[k]->time) << ", graph 0 to "
      << Num(data.contact[k]->time) << ", graph 1 nohead lw 1 dt 2 lc rgb '" << kRunColours[k % 5] << "'\n"
      << "  set label " << k + 1 << " " << GnuplotQuoted("first contact: " + data.contact[k]->obstacle + " (" + runs[k].label + ")")
      << " at " << Num(data.contact[k]->time) << ", graph " << Num(0.95 - 0.06 * static_cast<double>(k))
      << " left offset 0.5,0 noenhanced tc rgb '" << kRunColours[k % 5] << "'\n";
  }
  p << "  plot ";
  for (size_t k = 0; k < runs.size(); ++k) {
    p << "'run_" << k << ".dat' u 1:11 w l lw 2 lc rgb '" << kRunColours[k % 5] << "' title "
      << GnuplotQuoted(GnuplotPlain(runs[k].label)) << ", ";
  }
  p << "0 w l lw 1 lc rgb 'black' title 'contact (0 m)'\n";
  for (size_t k = 0; k < runs.size(); ++k) {
    if (data.contact[k]) p << "  unset arrow " << k + 1 << "\n  unset label " << k + 1 << "\n";
  }
  return p.str();
}

// Runs gnuplot on the scripts of argv in `dir` (their paths relative to it); its stderr
// goes to dir/gnuplot.log.
// Every figure's script, in the order of PlotNames().
std::vector<std::pair<std::string, std::string>> Scripts(const Scene& scene, const std::vector<PlotRun>& runs,
                                                         const PlotData& data) {
  const scene::PlotOutputConfig& p = scene.output.plots;
  const scene::RobotConfig& robot = scene.robot;
  const std::string name = GnuplotPlain(scene.name);
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("route", FigureScript(scene, "route", p.width, RouteHeight(data.route, p.width),
                                         RouteBody(scene, runs, data)));
  out.emplace_back("position", FigureScript(scene, "position", p.width, p.height,
                                            TimeBody(name + ": position", scene.duration, runs,
                                                     {{2, "x (m)", {}, {}}, {3, "y (m)", {}, {}}})));
  out.emplace_back("state", FigureScript(scene, "state", p.width, p.height,
                                         TimeBody(name + ": heading, speed, steering", scene.duration, runs,
                                                  {{4, "θ (rad)", {}, {}},
                                                   {5, "v (m/s)", robot.max_speed, {}},
                                                   {6, "φ (rad)", robot.max_steer, {}}})));
  // With a safety filter the law's own input (dotted) shows what the filter changed.
  const bool filtered = controllers::HasFilter(scene.controller.safety_filter);
  const std::string inputs = filtered ? ": inputs (applied; commanded dashed; nominal, before the filter, dotted)"
                                      : ": inputs (applied, and commanded dashed)";
  out.emplace_back("input", FigureScript(scene, "input", p.width, p.height,
                                         TimeBody(name + inputs, scene.duration, runs,
                                                  {{9, "a (m/s²)", robot.max_accel, 7, filtered ? std::optional(12) : std::nullopt},
                                                   {10, "ω (rad/s)", robot.max_steer_rate, 8,
                                                    filtered ? std::optional(13) : std::nullopt}})));
  out.emplace_back("clearance", FigureScript(scene, "clearance", p.width, p.height, ClearanceBody(scene, runs, data)));
  return out;
}

}  // namespace

const std::vector<std::string>& PlotNames() {
  static const std::vector<std::string> names = {"route", "position", "state", "input", "clearance"};
  return names;
}

std::vector<std::pair<std::string, std::string>> PlotScripts(const Scene& scene, const std::vector<PlotRun>& runs) {
  return Scripts(scene, runs, MakePlotData(scene, runs));
}

namespace {

FigureSet Figures(const Scene& scene, const std::vector<PlotRun>& runs) {
  if (runs.empty()) throw std::invalid_argument("WritePlots: no runs to draw");
  for (const PlotRun& r : runs) {
    if (!r.result || r.result->trajectory.empty()) {
      throw std::invalid_argument("WritePlots: run '" + r.label + "' has no trajectory");
    }
  }
  PlotData data = MakePlotData(scene, runs);
  std::vector<std::pair<std::string, std::string>> scripts = Scripts(scene, runs, data);
  return {std::move(data.files), std::move(scripts), scene.output.plots.formats};
}

}  // namespace

std::vector<std::string> PlotFileNames(const Scene& scene, const std::vector<PlotRun>& runs) {
  return FigureFileNames(Figures(scene, runs));
}

std::vector<fs::path> WritePlots(const Scene& scene, const std::vector<PlotRun>& runs, const fs::path& dir) {
  return WriteFigures(Figures(scene, runs), dir);
}

}  // namespace testbed::outputs
