#include "outputs/metrics_json.h"

#include <cmath>

#include "scene/canonical_scene.h"

namespace testbed::outputs {

using engine::CollisionEvent;
using engine::RunMetrics;
using scene::Scene;

namespace {

nlohmann::ordered_json Optional(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

// JSON has no infinity: a run without obstacles has no clearance to report.
nlohmann::ordered_json Finite(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

const char* RobotPartName(int part) {
  static constexpr const char* kWheels[] = {"wheel_front_left", "wheel_front_right",
                                            "wheel_rear_left", "wheel_rear_right"};
  return part >= 0 && part < 4 ? kWheels[part] : "chassis";
}

nlohmann::ordered_json FilterJson(const Scene& scene, const std::optional<engine::FilterMetrics>& f) {
  if (!f) return nullptr;
  return {{"type", controllers::FilterName(scene.controller.safety_filter)},
          {"barrier_active_steps", f->barrier_active_steps},
          {"input_bound_active_steps", f->input_bound_active_steps},
          {"limit_active_steps", f->limit_active_steps},
          {"slack_steps", f->slack_steps},
          {"max_slack", f->max_slack},
          {"min_barrier", Finite(f->min_barrier)},
          {"min_barrier_time", std::isfinite(f->min_barrier) ? nlohmann::ordered_json(f->min_barrier_time)
                                                              : nlohmann::ordered_json(nullptr)},
          {"failures", f->failures}};
}

nlohmann::ordered_json Vector(const controllers::StateVector& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::ordered_json SensingJson(const engine::SensingMetrics& m) {
  // No obstacle ever shown: no error to speak of (null, not a perfect 0).
  const auto error = [&m](double v) {
    return m.shown_pairs > 0 ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
  };
  return {{"obstacle_measurements", m.measurements},
          {"dropped", m.dropped},
          {"out_of_range", m.out_of_range},
          {"out_of_view", m.out_of_view},
          {"shown_pairs", m.shown_pairs},
          {"held_pairs", m.held_pairs},
          {"absent_pairs", m.absent_pairs},
          {"obstacle_position_error", {{"rms", error(m.position_error_rms)}, {"max", error(m.position_error_max)}}},
          {"obstacle_velocity_error", {{"rms", error(m.velocity_error_rms)}, {"max", error(m.velocity_error_max)}}},
          {"state_error", {{"components", {"x", "y", "theta", "v", "phi"}},
                           {"rms", Vector(m.state_error_rms)},
                           {"max", Vector(m.state_error_max)}}}};
}

// A law's run value: a count as an integer, a flag as a boolean, a number (null when not
// finite), a label as its text.
nlohmann::ordered_json LawValueJson(const controllers::DiagnosticColumn& c, double v) {
  using K = controllers::DiagnosticColumn::Kind;
  if (!std::isfinite(v)) return nullptr;
  switch (c.kind) {
    case K::kCount:
      if (std::abs(v) < 9.2e18) return static_cast<long>(v);  // within long
      return v;
    case K::kFlag: return v != 0.0;
    case K::kLabel:
      if (v >= 0 && v < static_cast<double>(c.labels.size())) return c.labels[static_cast<size_t>(v)];
      return nullptr;
    case K::kNumber: break;
  }
  // A whole number reads as one (a plug-in's counts are doubles): 428, not 428.0.
  if (std::abs(v) < 9007199254740992.0 && v == std::floor(v)) return static_cast<long long>(v);
  return v;
}

}  // namespace

nlohmann::ordered_json MetricsJson(const Scene& scene, const RunMetrics& m) {
  nlohmann::ordered_json j;
  j["scene"] = scene.name;
  j["scene_hash"] = SceneHash(scene);
  j["plant"] = ToString(scene.plant);
  j["controller"] = controllers::LawName(scene.controller.law);
  const std::optional<std::string_view> cost = controllers::CostNameOf(scene.controller);
  j["cost"] = cost ? nlohmann::ordered_json(*cost) : nlohmann::ordered_json(nullptr);
  if (const auto* plugin = std::get_if<controllers::PluginConfig>(&scene.controller.law)) {
    j["library"] = plugin->library;
    j["library_sha256"] = plugin->library_sha256.empty() ? nlohmann::ordered_json(nullptr)
                                                         : nlohmann::ordered_json(plugin->library_sha256);
  }
  if (const auto* python = std::get_if<controllers::PythonConfig>(&scene.controller.law)) j["callable"] = python->name;
  j["collision"] = m.collision;
  nlohmann::ordered_json hits = nlohmann::ordered_json::array();
  for (const CollisionEvent& c : m.collisions) {
    hits.push_back({{"time", c.time},
                    {"obstacle", c.name},
                    {"robot_part", RobotPartName(c.contact.robot_part)},
                    {"point", {c.contact.point.x(), c.contact.point.y(), c.contact.point.z()}},
                    {"impulse", Optional(c.contact.impulse)}});
  }
  j["collisions"] = hits;
  j["min_clearance"] = Finite(m.min_clearance);
  j["min_clearance_time"] = std::isfinite(m.min_clearance) ? nlohmann::ordered_json(m.min_clearance_time)
                                                           : nlohmann::ordered_json(nullptr);
  j["reach_time"] = Optional(m.reach_time);
  j["settle_time"] = Optional(m.settle_time);
  j["reach_tolerance"] = scene.goal.tolerance;
  j["path_length"] = m.path_length;
  j["final_error"] = m.final_error;
  j["max_abs_input"] = {{"a", m.max_abs_a},
                        {"omega", m.max_abs_omega},
                        {"max", std::max(m.max_abs_a, m.max_abs_omega)}};
  j["input_total_variation"] = {{"a", m.total_variation_a}, {"omega", m.total_variation_omega}};
  j["admissible"] = m.admissible;
  j["inadmissible_control_steps"] = m.inadmissible_control_steps;
  nlohmann::ordered_json limits;
  for (int i = 0; i < engine::kLimitCount; ++i) {
    const engine::LimitRecord& r = m.limits[i];
    limits[engine::LimitName(static_cast<engine::Limit>(i))] = {{"limit", r.limit},
                                                                {"tolerance", r.tolerance},
                                                                {"control_steps", r.control_steps},
                                                                {"worst", r.worst},
                                                                {"first_time", Optional(r.first_time)}};
  }
  j["limits"] = limits;
  // The law's run values: plug-ins' are named "plugin.NAME", so they meet no key above.
  for (size_t i = 0; i < m.law_columns.size() && i < m.law_values.size(); ++i) {
    j[m.law_columns[i].name] = LawValueJson(m.law_columns[i], m.law_values[i]);
  }
  j["control_steps"] = m.control_steps;
  j["warm_solves"] = m.warm_solves;
  j["saturation"] = {{"enabled", scene.robot.saturate_inputs},
                     {"saturated_steps", m.saturated_steps}};
  j["numerical_failure"] = m.numerical_failure ? nlohmann::ordered_json(*m.numerical_failure)
                                               : nlohmann::ordered_json(nullptr);
  j["max_tilt"] = m.max_tilt;
  j["max_tilt_time"] = m.max_tilt_time;
  j["simulated_time"] = m.simulated_time;
  j["stopped_early"] = m.stopped_early;
  j["safety_filter"] = FilterJson(scene, m.filter);
  if (m.sensing) j["sensing"] = SensingJson(*m.sensing);  // absent without: older files stay as they were
  return j;
}

}  // namespace testbed::outputs
