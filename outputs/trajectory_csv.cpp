#include "outputs/trajectory_csv.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "outputs/law_value_text.h"
#include "outputs/number_text.h"

namespace testbed::outputs {

using engine::ControlSample;
using scene::ObstacleConfig;
using scene::Scene;

namespace {

// The safety filter's columns (before the newline): the nominal input and what the filter did.
void AppendFilterCells(std::string* out, const ControlSample& s) {
  const controllers::FilterStep& f = s.filter;
  for (int i = 0; i < 2; ++i) {
    out->push_back(',');
    AppendNumber(out, s.nominal[i]);
  }
  out->append("," + std::to_string(f.obstacle_rows) + "," + std::to_string(f.active_obstacle_rows) + ",");
  if (std::isfinite(f.min_barrier)) AppendNumber(out, f.min_barrier);  // else empty: no obstacle
  out->push_back(',');
  AppendNumber(out, f.max_slack);
  out->append(f.input_bound_active ? ",1" : ",0");
  out->append(f.limit_active ? ",1" : ",0");
  out->append(f.failed ? ",1" : ",0");
}

// The sensing model's columns (before the newline): the state shown, then per obstacle the
// measurement shown, its age and whether it is this step's; empty cells when not shown.
void AppendSensingCells(std::string* out, const engine::SensingSample& m) {
  for (int i = 0; i < 5; ++i) {
    out->push_back(',');
    AppendNumber(out, m.state[i]);
  }
  for (const engine::ShownObstacle& o : m.obstacles) {
    if (!o.present) {
      out->append(",,,,,,");
      continue;
    }
    for (double v : {o.centre.x(), o.centre.y(), o.velocity.x(), o.velocity.y(), o.age}) {
      out->push_back(',');
      AppendNumber(out, v);
    }
    out->append(o.fresh ? ",1" : ",0");
  }
}

// The cells every row has: time, state, inputs (empty when `inputs` is false), clearances
// and obstacle centres, each followed by a comma.
void AppendPoseCells(std::string* out, const ControlSample& s, bool inputs) {
  auto field = [out](double v) {
    AppendNumber(out, v);
    out->push_back(',');
  };
  field(s.time);
  for (int i = 0; i < 5; ++i) field(s.state[i]);
  if (inputs) {
    for (int i = 0; i < 2; ++i) field(s.commanded[i]);
    for (int i = 0; i < 2; ++i) field(s.applied[i]);
  } else {
    out->append(",,,,");
  }
  if (const std::optional<double> least = LeastClearance(s)) {
    field(*least);
  } else {
    out->push_back(',');  // no obstacle, no clearance: an empty cell
  }
  for (size_t i = 0; i < s.obstacles.size(); ++i) {
    field(s.obstacles[i].x());
    field(s.obstacles[i].y());
    field(s.clearances[i]);
  }
}

// The run's end (RunResult::end), in a table of `columns` cells: no control there, so
// every cell after the obstacles' is empty.
void AppendEndRow(std::string* out, const ControlSample& s, size_t columns) {
  const size_t start = out->size();
  AppendPoseCells(out, s, false);
  const auto from = out->begin() + static_cast<std::ptrdiff_t>(start);
  const auto written = static_cast<size_t>(std::count(from, out->end(), ','));
  out->append(columns - written, ',');
  out->back() = '\n';  // the last cell's comma
}

void AppendRow(std::string* out, const ControlSample& s, const std::vector<controllers::DiagnosticColumn>& law,
               bool filter) {
  AppendPoseCells(out, s, true);
  for (size_t i = 0; i < law.size(); ++i) {
    if (i > 0) out->push_back(',');
    AppendLawValue(out, law[i], i < s.law_values.size() ? s.law_values[i] : std::nan(""));
  }
  if (law.empty() && !out->empty() && out->back() == ',') out->pop_back();  // no law column: none after the last
  if (filter) AppendFilterCells(out, s);
  if (s.sensing) AppendSensingCells(out, *s.sensing);
  out->push_back('\n');
}

}  // namespace

std::optional<double> LeastClearance(const ControlSample& s) {
  if (s.clearances.empty()) return std::nullopt;
  return *std::min_element(s.clearances.begin(), s.clearances.end());
}

std::string ObstacleColumn(const std::string& obstacle, const char* field) {
  return "obstacle." + obstacle + "." + field;
}

std::string TrajectoryCsv(const Scene& scene, const engine::RunResult& run) {
  const std::vector<ControlSample>& trajectory = run.trajectory;
  std::string out = "t,x,y,theta,v,phi,a_cmd,omega_cmd,a,omega,clearance";
  for (const ObstacleConfig& ob : scene.obstacles) {
    for (const char* field : {"x", "y", "clearance"}) out += "," + ObstacleColumn(ob.name, field);
  }
  for (const controllers::DiagnosticColumn& c : run.law_columns) out += "," + c.name;
  const bool filter = controllers::HasFilter(scene.controller.safety_filter);
  if (filter) {
    out += ",a_nom,omega_nom,cbf_rows,cbf_active_rows,cbf_min_barrier,cbf_slack,cbf_input_bound,cbf_limit,cbf_failed";
  }
  const bool sensing = scene::HasSensing(scene.sensing);
  if (sensing) {
    out += ",x_meas,y_meas,theta_meas,v_meas,phi_meas";
    for (const ObstacleConfig& ob : scene.obstacles) {
      for (const char* field : {"x_meas", "y_meas", "vx_meas", "vy_meas", "meas_age", "meas_fresh"}) {
        out += "," + ObstacleColumn(ob.name, field);
      }
    }
  }
  out += "\n";
  out.reserve(out.size() + trajectory.size() * (220 + 60 * scene.obstacles.size() + (filter ? 80 : 0) + (sensing ? 60 + 90 * scene.obstacles.size() : 0)));
  for (const ControlSample& s : trajectory) AppendRow(&out, s, run.law_columns, filter);
  if (run.end) {
    const auto header_end = out.begin() + static_cast<std::ptrdiff_t>(out.find('\n'));
    const auto columns = static_cast<size_t>(std::count(out.begin(), header_end, ',')) + 1;
    AppendEndRow(&out, *run.end, columns);
  }
  return out;
}

}  // namespace testbed::outputs
