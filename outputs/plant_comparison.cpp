#include "outputs/plant_comparison.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "scene/canonical_scene.h"

namespace testbed::outputs {

using engine::ControlSample;
using engine::RunMetrics;
using engine::RunResult;
using scene::Scene;

namespace {

PlantSummary Summarise(const RunMetrics& m) {
  PlantSummary s;
  s.collision = m.collision;
  if (!m.collisions.empty()) s.first_collision_time = m.collisions.front().time;
  s.reach_time = m.reach_time;
  s.path_length = m.path_length;
  s.max_abs_a = m.max_abs_a;
  s.max_abs_omega = m.max_abs_omega;
  s.min_clearance = m.min_clearance;
  s.final_error = m.final_error;
  s.simulated_time = m.simulated_time;
  return s;
}

nlohmann::ordered_json OrNull(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json SummaryJson(const PlantSummary& s) {
  nlohmann::ordered_json j;
  j["collision"] = s.collision;
  j["first_collision_time"] = OrNull(s.first_collision_time);
  j["reach_time"] = OrNull(s.reach_time);
  j["path_length"] = s.path_length;
  j["max_abs_input"] = {{"a", s.max_abs_a}, {"omega", s.max_abs_omega}};
  j["min_clearance"] = std::isfinite(s.min_clearance) ? nlohmann::ordered_json(s.min_clearance)
                                                      : nlohmann::ordered_json(nullptr);
  j["final_error"] = s.final_error;
  j["simulated_time"] = s.simulated_time;
  return j;
}

}  // namespace

PlantComparison ComparePlants(const RunResult& kinematic, const RunResult& dynamic) {
  PlantComparison c;
  c.kinematic = Summarise(kinematic.metrics);
  c.dynamic = Summarise(dynamic.metrics);
  const size_t n = std::min(kinematic.trajectory.size(), dynamic.trajectory.size());
  double sum_p2 = 0, sum_h2 = 0;
  for (size_t i = 0; i < n; ++i) {
    const ControlSample& k = kinematic.trajectory[i];
    const ControlSample& d = dynamic.trajectory[i];
    if (std::abs(k.time - d.time) > 1e-9) {
      std::ostringstream msg;
      msg << "ComparePlants: sample " << i << " is at t=" << k.time << " s (kinematic) but t="
          << d.time << " s (dynamic)";
      throw std::invalid_argument(msg.str());
    }
    const double dp = (d.state.head<2>() - k.state.head<2>()).norm();
    const double dh = std::abs(controllers::WrapAngle(d.state[controllers::kTheta] - k.state[controllers::kTheta]));
    if (dp > c.max_position_deviation) {
      c.max_position_deviation = dp;
      c.max_position_deviation_time = k.time;
    }
    c.max_heading_deviation = std::max(c.max_heading_deviation, dh);
    sum_p2 += dp * dp;
    sum_h2 += dh * dh;
  }
  c.samples = static_cast<long>(n);
  if (n > 0) {
    c.rms_position_deviation = std::sqrt(sum_p2 / static_cast<double>(n));
    c.rms_heading_deviation = std::sqrt(sum_h2 / static_cast<double>(n));
  }
  if (c.kinematic.reach_time && c.dynamic.reach_time) {
    c.reach_time_difference = *c.dynamic.reach_time - *c.kinematic.reach_time;
  }
  c.path_length_difference = c.dynamic.path_length - c.kinematic.path_length;
  return c;
}

nlohmann::ordered_json ComparisonJson(const Scene& scene, const PlantComparison& c) {
  nlohmann::ordered_json j;
  j["scene"] = scene.name;
  j["scene_hash"] = SceneHash(scene);
  j["samples"] = c.samples;
  j["position_deviation"] = {{"max", c.max_position_deviation},
                             {"rms", c.rms_position_deviation},
                             {"max_time", c.max_position_deviation_time}};
  j["heading_deviation"] = {{"max", c.max_heading_deviation}, {"rms", c.rms_heading_deviation}};
  j["reach_time_difference"] = OrNull(c.reach_time_difference);
  j["path_length_difference"] = c.path_length_difference;
  j["max_abs_input_difference"] = {{"a", c.dynamic.max_abs_a - c.kinematic.max_abs_a},
                                   {"omega", c.dynamic.max_abs_omega - c.kinematic.max_abs_omega}};
  j["collision_outcome"] = {{"kinematic", c.kinematic.collision},
                            {"dynamic", c.dynamic.collision},
                            {"same", c.kinematic.collision == c.dynamic.collision}};
  j["kinematic"] = SummaryJson(c.kinematic);
  j["dynamic"] = SummaryJson(c.dynamic);
  return j;
}

}  // namespace testbed::outputs
