// The same scene run on the kinematic and on the dynamic plant, compared: how far the
// dynamic robot strays from the ideal one, and how their metrics differ. Reported, never
// asserted (`testbed compare` writes it as comparison.json).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>

#include "engine/simulation.h"
#include "scene/scene.h"

namespace testbed::outputs {

// Per-plant figures that enter the comparison.
struct PlantSummary {
  bool collision = false;
  std::optional<double> first_collision_time;  // s
  std::optional<double> reach_time;            // s
  double path_length = 0.0;                    // m
  double max_abs_a = 0.0;                      // commanded (m/s²)
  double max_abs_omega = 0.0;                  // commanded (rad/s)
  double min_clearance = 0.0;                  // m (+inf without obstacles)
  double final_error = 0.0;                    // m
  double simulated_time = 0.0;                 // s
};

struct PlantComparison {
  PlantSummary kinematic, dynamic;
  // Over the control steps both runs reached (same times: same scene, same periods).
  long samples = 0;
  double max_position_deviation = 0.0;  // max ‖(x, y)_dyn − (x, y)_kin‖ (m)
  double rms_position_deviation = 0.0;  // m
  double max_heading_deviation = 0.0;   // max |wrap(θ_dyn − θ_kin)| (rad)
  double rms_heading_deviation = 0.0;   // rad
  double max_position_deviation_time = 0.0;  // s
  std::optional<double> reach_time_difference;  // dynamic − kinematic, when both reach (s)
  double path_length_difference = 0.0;           // dynamic − kinematic (m)
};

// Throws std::invalid_argument when the two trajectories' sample times disagree.
PlantComparison ComparePlants(const engine::RunResult& kinematic, const engine::RunResult& dynamic);

// comparison.json: the scene's name and hash, then the comparison; fixed key order.
nlohmann::ordered_json ComparisonJson(const scene::Scene& scene, const PlantComparison& c);

}  // namespace testbed::outputs
