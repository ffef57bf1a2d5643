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
#include "engine/obstacle_motion.h"
#include "outputs/number_text.h"
#include "outputs/plot_data.h"

namespace testbed::outputs {

using engine::CollisionEvent;
using engine::ControlSample;
using engine::MotionStart;
using engine::RunResult;
using engine::Scene;
using engine::ShapeConfig;
using engine::ShapeType;

namespace {

namespace fs = std::filesystem;

// Distinct, colour-blind-safe line colours (Okabe–Ito), one per run.
constexpr const char* kRunColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00"};

// gnuplot string literal in single quotes (a quote is doubled).
std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    out.push_back(c);
    if (c == '\'') out.push_back(c);
  }
  out.push_back('\'');
  return out;
}

// Escapes gnuplot's enhanced-text specials so scene names print as written.
std::string Plain(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') {
      out.push_back('\\');
    }
    out.push_back(c);
  }
  return out;
}

void WriteText(const fs::path& path, const std::string& text) { common::WriteFileChecked(path, text); }

// Why a tool may have failed to write into `dir` without saying so.
std::string FullnessOf(const fs::path& dir) {
  std::error_code ec;
  const fs::space_info space = fs::space(dir, ec);
  if (!ec && space.available < 4096) return "No space left on device";
  return "is the disk full, or a file-size limit reached?";
}

// gnuplot exits 0 even when it could not write a figure whole (a full disk leaves an empty
// or cut SVG): a PNG must end with its IEND chunk, an SVG with </svg>, a PDF with %%EOF.
bool LooksComplete(const fs::path& figure) {
  std::ifstream in(figure, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 16);
  std::string bytes(static_cast<size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(bytes.data(), tail);
  if (figure.extension() == ".png") {
    static const std::string kIend("IEND\xAE\x42\x60\x82", 8);
    return bytes.size() >= kIend.size() && bytes.compare(bytes.size() - kIend.size(), kIend.size(), kIend) == 0;
  }
  const std::string last = figure.extension() == ".pdf" ? "%%EOF" : "</svg>";
  const size_t end = bytes.find_last_not_of(" \n\r\t");
  return end != std::string::npos && end + 1 >= last.size() &&
         bytes.compare(end + 1 - last.size(), last.size(), last) == 0;
}

// A number for a gnuplot script.
std::string Num(double v) { return NumberText(v); }

const char* Extension(engine::PlotFormat f) {
  switch (f) {
    case engine::PlotFormat::kPng: return ".png";
    case engine::PlotFormat::kSvg: return ".svg";
    case engine::PlotFormat::kPdf: return ".pdf";
  }
  return "";
}

// The script's loop over the formats asked for, each with its terminal; `body` draws.
std::string FigureScript(const Scene& scene, const std::string& name, int width, int height,
                         const std::string& body) {
  const engine::PlotOutputConfig& p = scene.output.plots;
  const std::string font = "'sans," + Num(p.font_size) + "'";
  std::string formats;
  for (const engine::PlotFormat f : p.formats) {
    formats += (formats.empty() ? "" : " ") + std::string(engine::kPlotFormatNames.Name(f));
  }
  std::ostringstream s;
  s << "# " << name << " of scene '" << scene.name << "', written by testbed. `gnuplot " << name
    << ".gp` in this directory redraws it from the *.dat files beside it.\n"
    << "set encoding utf8\n"
    << "do for [fmt in '" << formats << "'] {\n"
    << "  reset\n  set grid\n"  // nothing carried over from another figure or format
    << "  if (fmt eq 'png') { set terminal pngcairo size " << width << "," << height << " font " << font << " }\n"
    << "  if (fmt eq 'svg') { set terminal svg size " << width << "," << height << " font " << font << " }\n"
    << "  if (fmt eq 'pdf') { set terminal pdfcairo size " << Num(width / 100.0) << "in," << Num(height / 100.0)
    << "in font " << font << " }\n"
    << "  set output '" << name << ".'.fmt\n"
    << body << "  set output\n}\n";
  return s.str();
}

// The route's height for its width: the map's aspect ratio, plus room for the title and
// the key below (pixels).
int RouteHeight(const Extent& e, int width) {
  const double aspect = (e.y1 - e.y0) / std::max(e.x1 - e.x0, 1e-9);
  return std::clamp(static_cast<int>(std::lround(0.8 * width * aspect)) + 220, 300, 8000);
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
    << "  set title " << Quoted(Plain(scene.name) + ": route") << "\n"
    << "  set object 1 circle at " << Num(goal.x()) << "," << Num(goal.y()) << " size "
    << Num(scene.goal.tolerance) << " fs empty border lc rgb '#009E73'\n"
    << "  plot ";
  if (!scene.obstacles.empty()) {
    p << "'obstacles_start.dat' u 1:2 w l lw 1 lc rgb '#555555' title 'obstacles at t = 0', "
      << "for [j=0:" << scene.obstacles.size() - 1 << "] 'obstacle_paths.dat' index j u 1:2 w l dt 2 "
      << "lc rgb '#888888' title (j == 0 ? 'obstacle paths' : ''), "
      << "'obstacle_marks.dat' u 1:2 w p pt 1 ps 0.8 lc rgb '#888888' notitle, "
      << "'obstacle_marks.dat' u 1:2:3 w labels noenhanced offset 0,0.8 font ',8' tc rgb '#666666' notitle, "
      << "'obstacle_names.dat' u 1:2:3 w labels noenhanced offset 0,-1 tc rgb '#333333' notitle, ";
    if (data.contact.front()) {
      p << "'obstacles_contact.dat' u 1:2 w l lw 2 lc rgb '#CC0000' title "
        << Quoted("obstacles at the first contact (t = " + Num(data.contact.front()->time) + " s)") << ", ";
    }
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    const std::string colour = kRunColours[k % 5];
    const std::string label = Plain(runs[k].label);
    p << "'run_" << k << ".dat' u 2:3 w l lw 2 lc rgb '" << colour << "' title " << Quoted("robot (" + label + ")")
      << ", 'robot_" << k << ".dat' index 0 u 1:2 w l lw 1 lc rgb '" << colour << "' title "
      << Quoted("outline at start and end (" + label + ")") << ", 'robot_" << k << ".dat' index 1 u 1:2 w l lw 1 lc rgb '"
      << colour << "' notitle, ";
    if (data.contact[k]) {
      p << "'robot_" << k << ".dat' index 2 u 1:2 w l lw 2 dt 1 lc rgb '#CC0000' title "
        << Quoted("outline at the first contact (" + label + ")") << ", 'collisions_" << k
        << ".dat' u 1:2 w p pt 2 ps 2.5 lw 2 lc rgb '" << colour << "' title " << Quoted("contact point (" + label + ")")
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

// One panel of a time figure: run_K.dat's `column` for every run (and `dashed` as the
// commanded value beside it), with ±`limit` as grey lines.
struct Panel {
  int column;
  std::string label;
  std::optional<double> limit;
  std::optional<int> commanded_column;
};

std::string PanelPlot(const std::vector<PlotRun>& runs, const Panel& panel) {
  std::ostringstream p;
  p << "  set ylabel " << Quoted(panel.label) << "\n  set xlabel 't (s)'\n  plot ";
  for (size_t k = 0; k < runs.size(); ++k) {
    const std::string colour = kRunColours[k % 5];
    const std::string label = Plain(runs[k].label);
    if (k) p << ", ";
    p << "'run_" << k << ".dat' u 1:" << panel.column << " w l lw 1.5 lc rgb '" << colour << "' title "
      << Quoted(panel.commanded_column ? "applied (" + label + ")" : label);
    if (panel.commanded_column) {
      p << ", 'run_" << k << ".dat' u 1:" << *panel.commanded_column << " w l lw 1 dt 2 lc rgb '" << colour
        << "' title " << Quoted("commanded (" + label + ")");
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
    << "  set multiplot layout " << panels.size() << ",1 title " << Quoted(title) << "\n";
  for (const Panel& panel : panels) p << PanelPlot(runs, panel);
  p << "  unset multiplot\n";
  return p.str();
}

// The clearance over time, the zero line (contact) and each run's first contact.
std::string ClearanceBody(const Scene& scene, const std::vector<PlotRun>& runs, const PlotData& data) {
  std::ostringstream p;
  p << "  set key outside right top vertical\n  set xrange [0:" << Num(scene.duration) << "]\n"
    << "  set title " << Quoted(Plain(scene.name) + ": clearance (planar; negative = penetration depth)") << "\n"
    << "  set xlabel 't (s)'\n  set ylabel 'least clearance over the obstacles (m)'\n";
  if (scene.obstacles.empty()) {
    p << "  set label 1 'no obstacles' at graph 0.5, 0.5 center\n  plot NaN notitle\n  unset label 1\n";
    return p.str();
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    if (!data.contact[k]) continue;
    p << "  set arrow " << k + 1 << " from " << Num(data.contact[k]->time) << ", graph 0 to "
      << Num(data.contact[k]->time) << ", graph 1 nohead lw 1 dt 2 lc rgb '" << kRunColours[k % 5] << "'\n"
      << "  set label " << k + 1 << " " << Quoted("first contact: " + data.contact[k]->obstacle + " (" + runs[k].label + ")")
      << " at " << Num(data.contact[k]->time) << ", graph " << Num(0.95 - 0.06 * static_cast<double>(k))
      << " left offset 0.5,0 noenhanced tc rgb '" << kRunColours[k % 5] << "'\n";
  }
  p << "  plot ";
  for (size_t k = 0; k < runs.size(); ++k) {
    p << "'run_" << k << ".dat' u 1:11 w l lw 2 lc rgb '" << kRunColours[k % 5] << "' title "
      << Quoted(Plain(runs[k].label)) << ", ";
  }
  p << "0 w l lw 1 lc rgb 'black' title 'contact (0 m)'\n";
  for (size_t k = 0; k < runs.size(); ++k) {
    if (data.contact[k]) p << "  unset arrow " << k + 1 << "\n  unset label " << k + 1 << "\n";
  }
  return p.str();
}

// Runs gnuplot on the scripts of argv in `dir` (their paths relative to it); its stderr
// goes to dir/gnuplot.log.
void RunGnuplot(const fs::path& dir, const std::vector<std::string>& argv) {
  const fs::path log = dir / "gnuplot.log";
  int code = 0;
  try {
    common::Subprocess gnuplot({argv, false, fs::path("/dev/null"), log, dir});
    code = gnuplot.Wait();
  } catch (const common::ProgramNotFound& e) {
    throw std::runtime_error(std::string("plots need gnuplot: ") + e.what() +
                             "; install it (Debian: apt-get install gnuplot-nox) or run without plots (--no-plots)");
  }
  if (code == 0) return;
  // gnuplot echoes the offending command first; its message is the last line.
  std::ifstream f(log);
  std::string line, first;
  while (std::getline(f, line))
    if (!line.empty()) first = line;
  throw std::runtime_error("gnuplot " + (dir / argv.back()).string() + " failed (exit status " +
                           std::to_string(code) + "): " + first);
}

// cairo writes the wall-clock time into every PDF (/CreationDate (D:YYYYMMDDHHmmSS...)),
// whatever SOURCE_DATE_EPOCH says: overwritten in place, same length, so that the
// cross-reference table's byte offsets stay right and two renders give the same bytes.
void FixPdfDate(const fs::path& pdf) {
  std::ifstream in(pdf, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::string kKey = "/CreationDate (D:";
  const size_t at = bytes.find(kKey);
  if (at == std::string::npos) return;
  const size_t begin = at + kKey.size();
  const size_t end = bytes.find(')', begin);
  if (end == std::string::npos) return;
  static const std::string kFixed = "20000101000000";  // 1 January 2000, 00:00:00
  for (size_t i = begin; i < end; ++i) {
    const size_t k = i - begin;
    bytes[i] = k < kFixed.size() ? kFixed[k] : (k == kFixed.size() ? 'Z' : ' ');
  }
  common::WriteFileChecked(pdf, bytes);
}

// Every figure's script, in the order of PlotNames().
std::vector<std::pair<std::string, std::string>> Scripts(const Scene& scene, const std::vector<PlotRun>& runs,
                                                         const PlotData& data) {
  const engine::PlotOutputConfig& p = scene.output.plots;
  const engine::RobotConfig& robot = scene.robot;
  const std::string name = Plain(scene.name);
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
  out.emplace_back("input", FigureScript(scene, "input", p.width, p.height,
                                         TimeBody(name + ": inputs (applied, and commanded dashed)", scene.duration,
                                                  runs,
                                                  {{9, "a (m/s²)", robot.max_accel, 7},
                                                   {10, "ω (rad/s)", robot.max_steer_rate, 8}})));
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

std::vector<fs::path> WritePlots(const Scene& scene, const std::vector<PlotRun>& runs, const fs::path& dir) {
  if (runs.empty()) throw std::invalid_argument("WritePlots: no runs to draw");
  for (const PlotRun& r : runs) {
    if (!r.result || r.result->trajectory.empty()) {
      throw std::invalid_argument("WritePlots: run '" + r.label + "' has no trajectory");
    }
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create plot directory '" + dir.string() + "'");
  const fs::path scratch = fs::absolute(dir).lexically_normal().string() + ".partial";
  fs::remove_all(scratch, ec);
  fs::create_directories(scratch, ec);
  if (ec) throw std::runtime_error("cannot create '" + scratch.string() + "'");
  try {
    const PlotData data = MakePlotData(scene, runs);
    std::vector<std::string> names;  // every file to move, figures last
    for (const auto& [name, text] : data.files) {
      WriteText(scratch / name, text);
      names.push_back(name);
    }
    std::vector<std::string> argv = {"gnuplot"};
    for (const auto& [name, text] : Scripts(scene, runs, data)) {
      WriteText(scratch / (name + ".gp"), text);
      names.push_back(name + ".gp");
      argv.push_back(name + ".gp");
    }
    RunGnuplot(scratch, argv);
    for (const std::string& name : PlotNames()) {
      for (const engine::PlotFormat f : scene.output.plots.formats) {
        const fs::path figure = scratch / (name + Extension(f));
        if (!LooksComplete(figure)) {
          throw std::runtime_error("gnuplot did not write '" + (dir / figure.filename()).string() + "' whole (" +
                                   FullnessOf(scratch) + ")");
        }
        if (f == engine::PlotFormat::kPdf) FixPdfDate(figure);
        names.push_back(figure.filename().string());
      }
    }
    std::vector<fs::path> written;
    try {
      for (const std::string& name : names) {
        fs::rename(scratch / name, dir / name);
        written.push_back(dir / name);
      }
    } catch (...) {
      for (const fs::path& p : written) fs::remove(p, ec);  // none rather than a mix
      throw;
    }
    fs::remove_all(scratch, ec);
    return written;
  } catch (...) {
    fs::remove_all(scratch, ec);
    throw;
  }
}

}  // namespace testbed::outputs
