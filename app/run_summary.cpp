#include "app/run_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "controllers/riccati_diagnostics.h"
#include "math/quantile.h"
#include "outputs/number_text.h"
#include "outputs/run_plots.h"

namespace testbed::app {
namespace {

std::string Seconds(const std::optional<double>& t) {
  if (!t) return "never";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", *t);
  return buf;
}

void PrintCollision(const engine::RunMetrics& m) {
  if (m.collisions.empty()) {
    std::printf("  collision       no\n");
    return;
  }
  const engine::CollisionEvent& first = m.collisions.front();
  std::printf("  collision       YES: '%s' at t=%.3f s (%s at (%.3f, %.3f) m", first.name.c_str(), first.time,
              first.contact.robot_part < 0 ? "chassis" : "wheel", first.contact.point.x(), first.contact.point.y());
  if (first.contact.impulse) std::printf(", impulse %.3g N*s", *first.contact.impulse);
  std::printf(")\n");
}

}  // namespace

void PrintSummary(const scene::Scene& scene, const engine::RunMetrics& m, double wall_s) {
  std::printf("scene %s (%s plant, %s", scene.name.c_str(), std::string(ToString(scene.plant)).c_str(),
              std::string(controllers::LawName(scene.controller.law)).c_str());
  if (const auto cost = controllers::CostNameOf(scene.controller)) std::printf(" cost %s", std::string(*cost).c_str());
  if (const auto* plugin = std::get_if<controllers::PluginConfig>(&scene.controller.law)) {
    std::printf(" %s", plugin->library.c_str());
  }
  std::printf(")\n");
  PrintCollision(m);
  if (std::isfinite(m.min_clearance)) {
    std::printf("  min clearance   %.4f m at t=%.3f s\n", m.min_clearance, m.min_clearance_time);
  } else {
    std::printf("  min clearance   none (no obstacles; null in metrics.json)\n");
  }
  std::printf("  reach time      %s   settle time %s\n", Seconds(m.reach_time).c_str(), Seconds(m.settle_time).c_str());
  std::printf("  path length     %.4f m   final error %.4f m\n", m.path_length, m.final_error);
  std::printf("  max |a|, |w|    %.4f m/s^2, %.4f rad/s   admissible %s\n", m.max_abs_a, m.max_abs_omega,
              m.admissible ? "yes" : "no");
  for (size_t i = 0; i < m.law_columns.size() && i < m.law_values.size(); ++i) {
    const std::string& name = m.law_columns[i].name;
    if (name == controllers::kRiccatiFailures) {
      std::printf("  riccati         %.0f failures of %ld control steps\n", m.law_values[i], m.control_steps);
    } else {
      std::printf("  %-15s %s\n", name.c_str(), outputs::NumberText(m.law_values[i]).c_str());
    }
  }
  if (m.max_tilt > 0.1) {
    std::printf("  max tilt        %.3f rad at t=%.3f s%s\n", m.max_tilt, m.max_tilt_time,
                m.max_tilt > 1.5707963 ? " (ROLLED OVER)" : "");
  }
  if (m.numerical_failure) std::printf("  NUMERICAL FAILURE: %s\n", m.numerical_failure->c_str());
  std::printf("  wall time       %.1f ms (%.0fx real time)\n", wall_s * 1e3,
              wall_s > 0 ? m.simulated_time / wall_s : 0.0);
}

void PrintFilterSummary(const engine::RunResult& run) {
  if (!run.metrics.filter) return;
  const engine::FilterMetrics& f = *run.metrics.filter;
  std::printf("  safety filter   barrier active %ld, input bound %ld, limit %ld steps; slack %ld steps (max %.3g m/s^2)\n",
              f.barrier_active_steps, f.input_bound_active_steps, f.limit_active_steps, f.slack_steps, f.max_slack);
  if (std::isfinite(f.min_barrier)) {
    std::printf("                  min barrier %.4f m at t=%.3f s\n", f.min_barrier, f.min_barrier_time);
  }
  if (f.failures > 0) std::printf("  FILTER: %ld steps with an unsolved QP (u = u_nom clamped)\n", f.failures);
  std::vector<double> us;
  for (const engine::ControlSample& s : run.trajectory) us.push_back(s.filter.seconds * 1e6);
  if (us.empty()) return;
  std::sort(us.begin(), us.end());
  std::printf("  filter time     median %.1f us, p99 %.1f us, max %.1f us per step\n", math::Quantile(us, 0.5),
              math::Quantile(us, 0.99), us.back());
}

void PrintSensingSummary(const engine::RunMetrics& m) {
  if (!m.sensing) return;
  const engine::SensingMetrics& s = *m.sensing;
  std::printf("  sensing         %ld obstacle measurements: %ld dropped, %ld out of range, %ld out of view\n",
              s.measurements, s.dropped, s.out_of_range, s.out_of_view);
  if (s.shown_pairs > 0) {
    std::printf("                  shown error: obstacle centre rms %.3g m (max %.3g), velocity rms %.3g m/s\n",
                s.position_error_rms, s.position_error_max, s.velocity_error_rms);
  } else {
    std::printf("                  no obstacle was ever shown to the controller\n");
  }
  std::printf("                  shown error: state x, y rms %.3g, %.3g m, theta %.3g rad\n", s.state_error_rms[0],
              s.state_error_rms[1], s.state_error_rms[2]);
}

void PrintComparison(const outputs::PlantComparison& c) {
  const outputs::PlantSummary& k = c.kinematic;
  const outputs::PlantSummary& d = c.dynamic;
  std::printf("                  %-14s %-14s\n", "kinematic", "dynamic");
  std::printf("  collision       %-14s %-14s\n", k.collision ? "YES" : "no", d.collision ? "YES" : "no");
  std::printf("  reach time      %-14s %-14s\n", Seconds(k.reach_time).c_str(), Seconds(d.reach_time).c_str());
  std::printf("  path length     %-14.4f %-14.4f m\n", k.path_length, d.path_length);
  std::printf("  final error     %-14.4f %-14.4f m\n", k.final_error, d.final_error);
  std::printf("  max |a|         %-14.4f %-14.4f m/s^2\n", k.max_abs_a, d.max_abs_a);
  std::printf("  max |w|         %-14.4f %-14.4f rad/s\n", k.max_abs_omega, d.max_abs_omega);
  std::printf("  deviation       position max %.4f m (t=%.2f s), rms %.4f m; heading max %.4f rad, rms %.4f rad\n",
              c.max_position_deviation, c.max_position_deviation_time, c.rms_position_deviation,
              c.max_heading_deviation, c.rms_heading_deviation);
}

std::string PlotsLine(const scene::Scene& scene, const outputs::OutputReport& report,
                      const std::filesystem::path& plots) {
  if (!report.plots) return "";
  std::string names, formats;
  for (const std::string& name : outputs::PlotNames()) names += (names.empty() ? "" : ",") + name;
  for (const scene::PlotFormat f : scene.output.plots.formats) {
    if (!formats.empty()) formats += ',';
    formats += scene::kPlotFormatNames.Name(f);
  }
  return "  plots           " + plots.string() + "/{" + names + "}.{" + formats + "} (and .gp, .dat)\n";
}

}  // namespace testbed::app
