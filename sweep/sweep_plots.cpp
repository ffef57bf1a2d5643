#include "sweep/sweep_plots.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "outputs/gnuplot_figures.h"
#include "outputs/number_text.h"
#include "sweep/sweep_summary.h"

namespace testbed::sweep {
namespace {

using outputs::GnuplotPlain;
using outputs::GnuplotQuoted;
using outputs::NumberText;

constexpr const char* kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
                                    "#000000"};
constexpr int kHistogramBins = 20;
constexpr size_t kMaxLabelledCells = 144;  // heat-map cells that get their rate as text

const std::vector<scene::PlotFormat> kFormats = {scene::PlotFormat::kPng, scene::PlotFormat::kSvg,
                                                  scene::PlotFormat::kPdf};

outputs::FigureFrame Frame(const std::string& name, const SweepManifest& m) {
  return {name, "sweep '" + m.name + "'", 900, 600, 10.0, kFormats};
}

const char* Colour(size_t k) { return kColours[k % (sizeof kColours / sizeof *kColours)]; }

// A figure with nothing to draw says why in its middle (gnuplot refuses to plot only
// undefined points, so an empty figure plots a line outside its range).
std::string EmptyPlot(const std::string& why) {
  return "  unset key\n  unset xtics\n  unset ytics\n  set label 1 " + GnuplotQuoted(why) +
         " at graph 0.5, 0.5 center\n  plot [0:1][0:1] -1 notitle\n";
}

// Values of one column for the rows of each method, where present.
std::map<std::string, std::vector<double>> ByMethod(const ResultsTable& t, const std::string& column) {
  std::map<std::string, std::vector<double>> out;
  const size_t method = t.Column("method"), c = t.Column(column);
  for (const auto& row : t.rows) {
    if (const auto v = FiniteCell(row[c])) out[row[method]].push_back(*v);
  }
  for (auto& [name, values] : out) std::sort(values.begin(), values.end());
  return out;
}

// The first appearance order of a column's values.
std::vector<std::string> Levels(const ResultsTable& t, size_t column) {
  std::vector<std::string> levels;
  for (const auto& row : t.rows) {
    if (std::find(levels.begin(), levels.end(), row[column]) == levels.end()) levels.push_back(row[column]);
  }
  return levels;
}

std::string Tics(const std::vector<std::string>& levels) {
  std::string tics = "(";
  for (size_t k = 0; k < levels.size(); ++k) {
    tics += (k ? ", " : "") + GnuplotQuoted(GnuplotPlain(levels[k])) + " " + std::to_string(k);
  }
  return tics + ")";
}

void HeatMaps(const SweepManifest& m, const ResultsTable& t, outputs::FigureSet* set) {
  if (m.grid.size() < 2) return;
  const size_t cx = t.Column(m.grid[0]), cy = t.Column(m.grid[1]), cm = t.Column("method"),
               co = t.Column("outcome");
  const std::vector<std::string> xs = Levels(t, cx), ys = Levels(t, cy);
  for (size_t k = 0; k < m.methods.size(); ++k) {
    const std::string name = "success-" + m.methods[k];
    const std::string title =
        "  set title " + GnuplotQuoted(GnuplotPlain(m.name + ": success rate, method " + m.methods[k])) + "\n";
    const auto of_method = [&](const std::vector<std::string>& row) { return row[cm] == m.methods[k]; };
    if (std::none_of(t.rows.begin(), t.rows.end(), of_method)) {  // a shard may hold none of its runs
      set->scripts.emplace_back(name, outputs::FigureScript(Frame(name, m), title + EmptyPlot("no runs")));
      continue;
    }
    std::map<std::pair<size_t, size_t>, std::pair<long, long>> cells;  // successes, runs
    for (const auto& row : t.rows) {
      if (!of_method(row)) continue;
      const auto x = static_cast<size_t>(std::find(xs.begin(), xs.end(), row[cx]) - xs.begin());
      const auto y = static_cast<size_t>(std::find(ys.begin(), ys.end(), row[cy]) - ys.begin());
      auto& [ok, n] = cells[{x, y}];
      ok += row[co] == "success";
      ++n;
    }
    std::string data = "# x index, y index, success rate\n";
    for (size_t y = 0; y < ys.size(); ++y) {
      for (size_t x = 0; x < xs.size(); ++x) {
        const auto it = cells.find({x, y});
        const double rate = it == cells.end() ? NAN : static_cast<double>(it->second.first) / static_cast<double>(it->second.second);
        data += std::to_string(x) + " " + std::to_string(y) + " " + (std::isnan(rate) ? "NaN" : NumberText(rate)) + "\n";
      }
      data += "\n";
    }
    set->data.emplace_back(name + ".dat", data);
    std::ostringstream b;
    b << title << "  set xlabel " << GnuplotQuoted(GnuplotPlain(m.grid[0])) << "\n"
      << "  set ylabel " << GnuplotQuoted(GnuplotPlain(m.grid[1])) << "\n"
      << "  set xtics " << Tics(xs) << " rotate by 45 right\n"
      << "  set ytics " << Tics(ys) << "\n"
      << "  set cbrange [0:1]\n  set cblabel 'success rate'\n  set palette defined (0 '#D55E00', 0.5 '#F0E442', 1 '#009E73')\n"
      << "  set xrange [-0.5:" << NumberText(static_cast<double>(xs.size()) - 0.5) << "]\n  set yrange [-0.5:" << NumberText(static_cast<double>(ys.size()) - 0.5) << "]\n"
      << "  unset grid\n  plot '" << name << ".dat' using 1:2:3 with image notitle";
    // Each cell's rate written on it, while the cells are large enough to hold it.
    if (xs.size() * ys.size() <= kMaxLabelledCells) {
      b << ", '' using 1:2:(sprintf('%.0f%%', 100 * $3)) with labels font ',8' notitle";
    }
    b << "\n";
    set->scripts.emplace_back(name, outputs::FigureScript(Frame(name, m), b.str()));
  }
}

// With one group key: each method's success rate against the key's values, with 95%
// Wilson intervals (the curves of a noise or latency study).
void SuccessByGroup(const SweepManifest& m, const ResultsTable& t, outputs::FigureSet* set) {
  if (m.groups.size() != 1) return;
  const size_t cg = t.Column(m.groups[0]), cm = t.Column("method"), co = t.Column("outcome");
  const std::vector<std::string> levels = Levels(t, cg);
  std::string plots;
  for (size_t k = 0; k < m.methods.size(); ++k) {
    std::vector<std::pair<long, long>> cells(levels.size());  // successes, runs
    for (const auto& row : t.rows) {
      if (row[cm] != m.methods[k]) continue;
      auto& [ok, n] = cells[static_cast<size_t>(std::find(levels.begin(), levels.end(), row[cg]) - levels.begin())];
      ok += row[co] == "success";
      ++n;
    }
    std::string data = "# level index, success rate, 95% interval low, high\n";
    for (size_t x = 0; x < levels.size(); ++x) {
      const auto [ok, n] = cells[x];
      if (n == 0) continue;
      const auto [lo, hi] = WilsonInterval(ok, n);
      data += std::to_string(x) + " " + NumberText(static_cast<double>(ok) / static_cast<double>(n)) + " " +
              NumberText(lo) + " " + NumberText(hi) + "\n";
    }
    const std::string file = "success-by-group-" + m.methods[k] + ".dat";
    set->data.emplace_back(file, data);
    plots += (plots.empty() ? "" : ", ") + ("'" + file + "' using ($1 + " +
                                            NumberText(0.04 * (static_cast<double>(k) - 0.5 * static_cast<double>(m.methods.size() - 1))) +
                                            "):2:3:4 with yerrorlines lw 2 pt 7 lc rgb '" + Colour(k) + "' title " +
                                            GnuplotQuoted(GnuplotPlain(m.methods[k])));
  }
  std::ostringstream b;
  b << "  set title " << GnuplotQuoted(GnuplotPlain(m.name + ": success rate against " + m.groups[0] + " (95% intervals)"))
    << "\n  set xlabel " << GnuplotQuoted(GnuplotPlain(m.groups[0])) << "\n  set ylabel 'success rate'\n"
    << "  set yrange [0:1]\n  set xtics " << Tics(levels) << "\n"
    << "  set xrange [-0.3:" << NumberText(static_cast<double>(levels.size()) - 0.7) << "]\n  set key outside right\n";
  b << (plots.empty() ? EmptyPlot("no runs") : "  plot " + plots + "\n");
  set->scripts.emplace_back("success-by-group", outputs::FigureScript(Frame("success-by-group", m), b.str()));
}

void ClearanceCdf(const SweepManifest& m, const ResultsTable& t, outputs::FigureSet* set) {
  const auto values = ByMethod(t, "min_clearance");
  std::ostringstream b;
  b << "  set title " << GnuplotQuoted(GnuplotPlain(m.name + ": minimum clearance per run")) << "\n"
    << "  set xlabel 'minimum clearance (m)'\n  set ylabel 'fraction of runs at or below'\n  set yrange [0:1]\n"
    << "  set key bottom right\n";
  std::string plots;
  for (size_t k = 0; k < m.methods.size(); ++k) {
    const auto it = values.find(m.methods[k]);
    if (it == values.end() || it->second.empty()) continue;
    const std::string file = "clearance-" + m.methods[k] + ".dat";
    std::string data = "# min clearance (m), empirical CDF\n";
    for (size_t i = 0; i < it->second.size(); ++i) {
      data += NumberText(it->second[i]) + " " + NumberText(static_cast<double>(i + 1) / static_cast<double>(it->second.size())) + "\n";
    }
    set->data.emplace_back(file, data);
    plots += (plots.empty() ? "" : ", ") + ("'" + file + "' using 1:2 with steps lw 2 lc rgb '" + Colour(k) +
                                            "' title " + GnuplotQuoted(GnuplotPlain(m.methods[k])));
  }
  if (plots.empty()) {
    b << EmptyPlot(t.rows.empty() ? "no runs" : "no run has obstacles");
  } else {
    b << "  set arrow from 0, graph 0 to 0, graph 1 nohead dt 2 lc rgb '#777777'\n  plot " << plots << "\n";
  }
  set->scripts.emplace_back("clearance-cdf", outputs::FigureScript(Frame("clearance-cdf", m), b.str()));
}

void ReachHistogram(const SweepManifest& m, const ResultsTable& t, outputs::FigureSet* set) {
  const auto values = ByMethod(t, "reach_time");
  double most = 0.0;
  for (const auto& [name, v] : values) most = std::max(most, v.empty() ? 0.0 : v.back());
  const double width = most > 0 ? most / kHistogramBins : 1.0;
  std::ostringstream b;
  b << "  set title " << GnuplotQuoted(GnuplotPlain(m.name + ": reach time of the runs that reached the goal"))
    << "\n  set xlabel 'reach time (s)'\n  set ylabel 'runs'\n  set style fill transparent solid 0.35 border\n";
  std::string plots;
  for (size_t k = 0; k < m.methods.size(); ++k) {
    const auto it = values.find(m.methods[k]);
    if (it == values.end() || it->second.empty()) continue;
    std::vector<long> counts(kHistogramBins, 0);
    for (double v : it->second) ++counts[std::min<size_t>(kHistogramBins - 1, static_cast<size_t>(v / width))];
    const std::string file = "reach-" + m.methods[k] + ".dat";
    std::string data = "# bin centre (s), runs\n";
    for (int i = 0; i < kHistogramBins; ++i) data += NumberText((i + 0.5) * width) + " " + std::to_string(counts[static_cast<size_t>(i)]) + "\n";
    set->data.emplace_back(file, data);
    plots += (plots.empty() ? "" : ", ") + ("'" + file + "' using 1:2 with boxes lc rgb '" + std::string(Colour(k)) +
                                            "' title " + GnuplotQuoted(GnuplotPlain(m.methods[k])));
  }
  b << "  set boxwidth " << NumberText(width) << "\n";
  if (plots.empty()) {
    b << EmptyPlot(t.rows.empty() ? "no runs" : "no run reached the goal");
  } else {
    b << "  set xrange [0:*]\n  set yrange [0:*]\n  plot " << plots << "\n";
  }
  set->scripts.emplace_back("reach-time", outputs::FigureScript(Frame("reach-time", m), b.str()));
}

}  // namespace

outputs::FigureSet SweepFigures(const SweepManifest& m, const ResultsTable& t) {
  outputs::FigureSet set;
  set.formats = kFormats;
  HeatMaps(m, t, &set);
  SuccessByGroup(m, t, &set);
  ClearanceCdf(m, t, &set);
  ReachHistogram(m, t, &set);
  return set;
}

std::vector<std::filesystem::path> WriteSweepPlots(const SweepManifest& m, const ResultsTable& t,
                                                   const std::filesystem::path& dir) {
  return outputs::WriteFigures(SweepFigures(m, t), dir);
}

}  // namespace testbed::sweep
