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

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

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
// or cut SVG): a PNG must end with its IEND chunk, an SVG with </svg>.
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
  const size_t end = bytes.find_last_not_of(" \n\r\t");
  return end != std::string::npos && end + 1 >= 6 && bytes.compare(end + 1 - 6, 6, "</svg>") == 0;
}

// Appends the numbers as one whitespace-separated data row.
void AppendRow(std::string* out, std::initializer_list<double> values) {
  bool first = true;
  for (double v : values) {
    if (!first) out->push_back(' ');
    out->append(Num(v));
    first = false;
  }
  out->push_back('\n');
}

std::string RouteData(const RunResult& r) {
  std::string out;
  for (const ControlSample& s : r.trajectory) {
    AppendRow(&out, {s.time, s.state[controllers::kX], s.state[controllers::kY], s.state[controllers::kTheta],
                     s.state[controllers::kV], s.state[controllers::kPhi],
                     s.commanded[controllers::kAccel], s.commanded[controllers::kSteerRate]});
  }
  return out;
}

// One block per obstacle (two blank lines apart, for gnuplot's `index`): its centre path.
std::string ObstaclePaths(const Scene& scene, const RunResult& r) {
  std::string out;
  for (size_t j = 0; j < scene.obstacles.size(); ++j) {
    for (const ControlSample& s : r.trajectory) {
      if (j < s.obstacles.size()) AppendRow(&out, {s.obstacles[j].x(), s.obstacles[j].y()});
    }
    out += "\n\n";
  }
  return out;
}

// Footprints at t = 0 as closed polylines (one blank line apart): circles for cylinders
// and spheres, rectangles for boxes.
std::string Outlines(const Scene& scene, const RunResult& r) {
  std::string out;
  for (size_t j = 0; j < scene.obstacles.size(); ++j) {
    const ShapeConfig& sh = scene.obstacles[j].shape;
    const Eigen::Vector2d c =
        r.trajectory.empty() || r.trajectory.front().obstacles.size() <= j
            ? MotionStart(scene.obstacles[j].motion)
            : r.trajectory.front().obstacles[j];
    if (sh.type == ShapeType::kBox) {
      const double co = std::cos(sh.yaw), si = std::sin(sh.yaw);
      const double hx = sh.size.x() / 2, hy = sh.size.y() / 2;
      for (const auto& [u, v] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}, {hx, hy}}) {
        AppendRow(&out, {c.x() + co * u - si * v, c.y() + si * u + co * v});
      }
    } else {
      for (int k = 0; k <= 48; ++k) {
        const double a = 2 * std::numbers::pi * k / 48;
        AppendRow(&out, {c.x() + sh.radius * std::cos(a), c.y() + sh.radius * std::sin(a)});
      }
    }
    out += "\n";
  }
  return out;
}

// Where each run first touched each obstacle: the contact point.
std::string Collisions(const std::vector<PlotRun>& runs) {
  std::string out;
  for (const PlotRun& run : runs) {
    for (const CollisionEvent& c : run.result->metrics.collisions) {
      AppendRow(&out, {c.contact.point.x(), c.contact.point.y()});
    }
  }
  return out;
}

bool AnyCollision(const std::vector<PlotRun>& runs) {
  for (const PlotRun& r : runs)
    if (!r.result->metrics.collisions.empty()) return true;
  return false;
}

// `plot` terms of one time-series column for every run.
std::string SeriesTerms(const std::vector<PlotRun>& runs, int column, double scale = 1.0) {
  std::string out;
  for (size_t k = 0; k < runs.size(); ++k) {
    if (k) out += ", ";
    out += "'route_" + std::to_string(k) + ".dat' u 1:($" + std::to_string(column) + "*" +
           Num(scale) + ") w l lw 1.5 lc rgb '" + kRunColours[k % 5] + "' title " +
           Quoted(Plain(runs[k].label));
  }
  return out;
}

std::string RoutePlot(const Scene& scene, const std::vector<PlotRun>& runs) {
  const Eigen::Vector2d start = scene.start.head<2>();
  const Eigen::Vector2d goal = scene.goal.position;
  std::ostringstream p;
  // The key goes below the map so that it can never hide the goal or a collision.
  p << "  set size ratio -1\n  set key below horizontal\n  set xlabel 'x (m)'\n  set ylabel 'y (m)'\n"
    << "  set title " << Quoted(Plain(scene.name) + ": route") << "\n"
    << "  set object 1 circle at " << Num(goal.x()) << "," << Num(goal.y()) << " size "
    << Num(scene.goal.tolerance) << " fs empty border lc rgb '#009E73'\n"
    << "  plot ";
  if (!scene.obstacles.empty()) {
    p << "'outlines.dat' u 1:2 w l lw 1 lc rgb '#555555' title 'obstacles at t = 0', "
      << "for [j=0:" << scene.obstacles.size() - 1 << "] 'obstacles.dat' index j u 1:2 w l dt 2 "
      << "lc rgb '#888888' title (j == 0 ? 'obstacle paths' : ''), ";
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    p << "'route_" << k << ".dat' u 2:3 w l lw 2 lc rgb '" << kRunColours[k % 5] << "' title "
      << Quoted("robot (" + Plain(runs[k].label) + ")") << ", ";
  }
  p << "'+' u (" << Num(start.x()) << "):(" << Num(start.y())
    << ") every ::0::0 w p pt 7 ps 1.5 lc rgb 'black' title 'start', "
    << "'+' u (" << Num(goal.x()) << "):(" << Num(goal.y())
    << ") every ::0::0 w p pt 9 ps 1.8 lc rgb '#009E73' title 'goal'";
  if (AnyCollision(runs)) {
    p << ", 'collisions.dat' u 1:2 w p pt 2 ps 2.5 lw 2 lc rgb 'red' title 'collision'";
  }
  p << "\n  unset object 1\n  unset title\n  set size noratio\n  set key outside right top vertical\n";
  return p.str();
}

// A stack of time plots (column, y label, scale) sharing the time axis.
std::string TimePlots(const std::string& title, double duration, const std::vector<PlotRun>& runs,
                      const std::vector<std::tuple<int, std::string, double>>& panels) {
  std::ostringstream p;
  p << "  set xrange [0:" << Num(duration) << "]\n"
    << "  set multiplot layout " << panels.size() << ",1 title " << Quoted(title) << "\n";
  for (const auto& [column, label, scale] : panels) {
    p << "  set ylabel " << Quoted(label) << "\n  set xlabel 't (s)'\n  plot "
      << SeriesTerms(runs, column, scale) << "\n";
  }
  p << "  unset multiplot\n  set autoscale x\n";
  return p.str();
}

// Runs gnuplot on `script`; its stderr goes to dir/gnuplot.log.
void RunGnuplot(const fs::path& dir, const fs::path& script) {
  const fs::path log = dir / "gnuplot.log";
  int code = 0;
  try {
    common::Subprocess gnuplot({{"gnuplot", script.string()}, false, fs::path("/dev/null"), log});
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
  throw std::runtime_error("gnuplot " + script.string() + " failed (exit status " + std::to_string(code) +
                           "): " + first);
}

}  // namespace

const std::vector<std::string>& PlotNames() {
  static const std::vector<std::string> names = {"route", "position", "state", "input"};
  return names;
}

std::string PlotScript(const Scene& scene, const std::vector<PlotRun>& runs) {
  const std::string name = Plain(scene.name);
  std::ostringstream s;
  s << "# Figures of scene '" << scene.name << "' (written by testbed; data in *.dat)\n"
    << "set encoding utf8\nset grid\nset key outside right top box\n"
    << "do for [fmt in 'png svg'] {\n"
    << "  if (fmt eq 'png') { set terminal pngcairo size 1000,800 font 'sans,10' }"
    << " else { set terminal svg size 1000,800 font 'sans,10' }\n"
    << "  set output 'route.'.fmt\n"
    << RoutePlot(scene, runs)
    << "  set output 'position.'.fmt\n"
    << TimePlots(name + ": position", scene.duration, runs, {{2, "x (m)", 1.0}, {3, "y (m)", 1.0}})
    << "  set output 'state.'.fmt\n"
    << TimePlots(name + ": heading, speed, steering", scene.duration, runs,
                 {{4, "θ (rad)", 1.0}, {5, "v (m/s)", 1.0}, {6, "φ (rad)", 1.0}})
    << "  set output 'input.'.fmt\n"
    << TimePlots(name + ": inputs (commanded)", scene.duration, runs, {{7, "a (m/s²)", 1.0}, {8, "ω (rad/s)", 1.0}})
    << "  set output\n"
    << "}\n";
  return s.str();
}

std::vector<fs::path> WritePlots(const Scene& scene, const std::vector<PlotRun>& runs,
                                 const fs::path& dir) {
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
    for (size_t k = 0; k < runs.size(); ++k) {
      WriteText(scratch / ("route_" + std::to_string(k) + ".dat"), RouteData(*runs[k].result));
    }
    WriteText(scratch / "obstacles.dat", ObstaclePaths(scene, *runs.front().result));
    WriteText(scratch / "outlines.dat", Outlines(scene, *runs.front().result));
    WriteText(scratch / "collisions.dat", Collisions(runs));
    WriteText(scratch / "plots.gp", "cd " + Quoted(scratch.string()) + "\n" + PlotScript(scene, runs));
    RunGnuplot(scratch, scratch / "plots.gp");
    for (const std::string& name : PlotNames()) {
      for (const char* ext : {".png", ".svg"}) {
        if (!LooksComplete(scratch / (name + ext))) {
          throw std::runtime_error("gnuplot did not write '" + (dir / (name + ext)).string() + "' whole (" +
                                   FullnessOf(scratch) + ")");
        }
      }
    }
    std::vector<fs::path> written;
    try {
      for (const std::string& name : PlotNames()) {
        for (const char* ext : {".png", ".svg"}) {
          const fs::path target = dir / (name + ext);
          fs::rename(scratch / (name + ext), target);
          written.push_back(target);
        }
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
