#include "outputs/plot_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "controllers/bicycle_model.h"
#include "controllers/robot_geometry.h"
#include "outputs/number_text.h"
#include "outputs/trajectory_csv.h"
#include "scene/robot_config.h"
#include "scene/view_region.h"

namespace testbed::outputs {

using engine::CollisionEvent;
using engine::ControlSample;
using engine::RunResult;
using scene::Scene;
using scene::ShapeConfig;
using scene::ShapeType;

namespace {

// Time marks: a body gets none where it moved less than this since its last one (m).
constexpr double kMarkMinMove = 0.01;

void AppendRow(std::string* out, std::initializer_list<double> values) {
  bool first = true;
  for (double v : values) {
    if (!first) out->push_back(' ');
    AppendNumber(out, v);
    first = false;
  }
  out->push_back('\n');
}

// gnuplot's quoted string in a data file (names are [A-Za-z0-9_.-], times are numbers).
void AppendLabelRow(std::string* out, const Eigen::Vector2d& at, const std::string& label) {
  AppendNumber(out, at.x());
  out->push_back(' ');
  AppendNumber(out, at.y());
  *out += " \"" + label + "\"\n";
}

// The last sample at or before t (the first one when t precedes them all).
const ControlSample& SampleAt(const RunResult& r, double t) {
  const auto after = std::upper_bound(r.trajectory.begin(), r.trajectory.end(), t,
                                      [](double time, const ControlSample& s) { return time < s.time; });
  return after == r.trajectory.begin() ? r.trajectory.front() : *(after - 1);
}

// The instants of the time marks on every path: the multiples of the largest step m·10ⁿ
// (m = 1, 2, 5) that puts at least 4 of them in (0, end] (s).
std::vector<double> MarkTimes(double end) {
  std::vector<double> times;
  if (!(end > 0) || !std::isfinite(end)) return times;
  for (int n = static_cast<int>(std::ceil(std::log10(end))); times.empty(); --n) {
    for (const int m : {5, 2, 1}) {
      const double step = m * std::pow(10.0, n);
      const auto count = static_cast<long>(std::floor(end / step * (1 + 1e-12)));
      if (count < 4) continue;
      for (long k = 1; k <= count; ++k) times.push_back(static_cast<double>(k) * step);
      break;
    }
  }
  return times;
}

// A mark's label: its instant in at most 12 significant digits (3 · 0.2 prints as 0.6).
std::string MarkLabel(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g s", t);
  return text;
}

// Marks at `times` (up to the run's end) along the path `position(sample)` of run `r`,
// skipping those less than kMarkMinMove from the last mark (or from the start).
template <typename Position>
void AppendMarks(std::string* out, const RunResult& r, const std::vector<double>& times, Position position) {
  Eigen::Vector2d last = position(r.trajectory.front());
  for (const double t : times) {
    if (t > r.trajectory.back().time * (1 + 1e-12)) break;
    const Eigen::Vector2d at = position(SampleAt(r, t * (1 + 1e-12)));
    if ((at - last).norm() < kMarkMinMove) continue;
    AppendLabelRow(out, at, MarkLabel(t));
    last = at;
  }
}

// A footprint as a closed polyline: a circle for cylinders and spheres, the box's rectangle.
std::vector<Eigen::Vector2d> Footprint(const ShapeConfig& shape, const Eigen::Vector2d& c) {
  std::vector<Eigen::Vector2d> points;
  if (shape.type == ShapeType::kBox) {
    const double cy = std::cos(shape.yaw), sy = std::sin(shape.yaw);
    const double hx = shape.size.x() / 2, hy = shape.size.y() / 2;
    for (const auto& [u, v] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}, {hx, hy}}) {
      points.emplace_back(c.x() + cy * u - sy * v, c.y() + sy * u + cy * v);
    }
  } else {
    for (int k = 0; k <= 48; ++k) {
      const double a = 2 * std::numbers::pi * k / 48;
      points.emplace_back(c.x() + shape.radius * std::cos(a), c.y() + shape.radius * std::sin(a));
    }
  }
  return points;
}

// The body's rectangle at a rear-axle pose (x, y, θ), closed.
std::vector<Eigen::Vector2d> BodyOutline(const controllers::RobotGeometry& g, const controllers::StateVector& s) {
  const double forward = controllers::BodyCentreInAxleFrame(g).x();
  const double c = std::cos(s[controllers::kTheta]), sn = std::sin(s[controllers::kTheta]);
  const Eigen::Vector2d centre = s.head<2>() + forward * Eigen::Vector2d(c, sn);
  std::vector<Eigen::Vector2d> points;
  const double hx = g.body_length / 2, hy = g.body_width / 2;
  for (const auto& [u, v] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}, {hx, hy}}) {
    points.push_back(centre + Eigen::Vector2d(c * u - sn * v, sn * u + c * v));
  }
  return points;
}

void AppendPolyline(std::string* out, const std::vector<Eigen::Vector2d>& points) {
  for (const Eigen::Vector2d& p : points) AppendRow(out, {p.x(), p.y()});
}

// The route's area: output.plots.region, else every run's path with the obstacles as run 0
// saw them until the last of the runs first reached the goal (scene::ViewRegion).
Extent RouteRegion(const Scene& scene, const std::vector<RunResult>& runs) {
  Eigen::Vector4d r;
  if (scene.output.plots.region) {
    r = *scene.output.plots.region;
  } else {
    std::optional<double> reached = 0.0;
    for (const RunResult& run : runs) {
      reached = run.metrics.reach_time && reached ? std::optional(std::max(*reached, *run.metrics.reach_time))
                                                  : std::nullopt;
    }
    scene::ViewRegion view(scene, reached);
    for (size_t k = 0; k < runs.size(); ++k) {
      for (const ControlSample& s : runs[k].trajectory) {
        view.Add(s.time, s.state.head<2>(), k == 0 ? s.obstacles : std::vector<Eigen::Vector2d>{});
      }
    }
    r = view.Region();
  }
  return {r[0], r[1], r[2], r[3]};
}

void AppendSample(std::string* out, const ControlSample& s, double theta) {
  const double clearance = LeastClearance(s).value_or(std::numeric_limits<double>::quiet_NaN());
  AppendRow(out, {s.time, s.state[controllers::kX], s.state[controllers::kY], theta, s.state[controllers::kV],
                  s.state[controllers::kPhi], s.commanded[controllers::kAccel], s.commanded[controllers::kSteerRate],
                  s.applied[controllers::kAccel], s.applied[controllers::kSteerRate], clearance,
                  s.nominal[controllers::kAccel], s.nominal[controllers::kSteerRate]});
}

// A wrapped θ jumps by about 2π where it crosses ±π: a row with θ = NaN before the sample
// after the jump breaks θ's line there (gnuplot draws no segment to an undefined point);
// the row repeats that sample, so the other columns' lines are unchanged.
std::string RunSeries(const RunResult& r, bool unwrap_heading) {
  std::string out;
  std::optional<double> previous;
  for (const ControlSample& s : r.trajectory) {
    const double raw = s.state[controllers::kTheta];
    const double theta = unwrap_heading ? raw : controllers::WrapAngle(raw);
    if (previous && std::abs(theta - *previous) > std::numbers::pi) {
      AppendSample(&out, s, std::numeric_limits<double>::quiet_NaN());
    }
    AppendSample(&out, s, theta);
    previous = theta;
  }
  return out;
}

}  // namespace

const std::string& PlotData::File(const std::string& name) const {
  for (const auto& [file, text] : files) {
    if (file == name) return text;
  }
  throw std::logic_error("PlotData: no data file " + name);
}

PlotData MakePlotData(const Scene& scene, const std::vector<PlotRun>& runs) {
  PlotData data;
  const controllers::RobotGeometry g = scene::GeometryOf(scene.robot);
  // Each run drawn to its end (RunResult::end, the state at t = duration; inputs NaN there,
  // which gnuplot leaves undrawn).
  std::vector<RunResult> ended;
  ended.reserve(runs.size());
  for (const PlotRun& run : runs) {
    ended.push_back(*run.result);
    if (run.result->end) ended.back().trajectory.push_back(*run.result->end);
  }
  double end = 0;
  for (const RunResult& r : ended) end = std::max(end, r.trajectory.back().time);
  const std::vector<double> mark_times = MarkTimes(end);
  for (size_t k = 0; k < ended.size(); ++k) {
    const RunResult& r = ended[k];
    const std::string suffix = std::to_string(k) + ".dat";
    data.files.emplace_back("run_" + suffix, RunSeries(r, scene.output.plots.unwrap_heading));
    std::optional<FirstContact> contact;
    if (!r.metrics.collisions.empty()) {
      contact = FirstContact{r.metrics.collisions.front().time, r.metrics.collisions.front().name};
    }
    data.contact.push_back(contact);
    std::string outlines;
    AppendPolyline(&outlines, BodyOutline(g, r.trajectory.front().state));
    outlines += "\n\n";
    AppendPolyline(&outlines, BodyOutline(g, r.trajectory.back().state));
    if (contact) {
      outlines += "\n\n";
      AppendPolyline(&outlines, BodyOutline(g, SampleAt(r, contact->time).state));
    }
    data.files.emplace_back("robot_" + suffix, outlines);
    std::string hits;
    for (const CollisionEvent& c : r.metrics.collisions) AppendRow(&hits, {c.contact.point.x(), c.contact.point.y()});
    data.files.emplace_back("collisions_" + suffix, hits);
    std::string robot_marks;
    AppendMarks(&robot_marks, r, mark_times, [](const ControlSample& s) { return Eigen::Vector2d(s.state.head<2>()); });
    data.files.emplace_back("robot_marks_" + suffix, robot_marks);
  }

  // Obstacles as run 0 saw them.
  const RunResult& r0 = ended.front();
  std::string paths, start, at_contact, marks, names;
  for (size_t j = 0; j < scene.obstacles.size(); ++j) {
    const ShapeConfig& shape = scene.obstacles[j].shape;
    for (const ControlSample& s : r0.trajectory) AppendRow(&paths, {s.obstacles[j].x(), s.obstacles[j].y()});
    paths += "\n\n";
    const Eigen::Vector2d first = r0.trajectory.front().obstacles[j];
    AppendPolyline(&start, Footprint(shape, first));
    start += "\n";
    AppendLabelRow(&names, first, scene.obstacles[j].name);
    if (data.contact.front()) {
      AppendPolyline(&at_contact, Footprint(shape, SampleAt(r0, data.contact.front()->time).obstacles[j]));
      at_contact += "\n";
    }
    AppendMarks(&marks, r0, mark_times, [j](const ControlSample& s) { return s.obstacles[j]; });
  }
  data.files.emplace_back("obstacle_paths.dat", paths);
  data.files.emplace_back("obstacles_start.dat", start);
  data.files.emplace_back("obstacles_contact.dat", at_contact);
  data.files.emplace_back("obstacle_marks.dat", marks);
  data.files.emplace_back("obstacle_names.dat", names);

  data.route = RouteRegion(scene, ended);
  return data;
}

}  // namespace testbed::outputs
