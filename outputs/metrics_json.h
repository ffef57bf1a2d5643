// metrics.json: every metric of a run, the scene's name and hash, plant, controller and
// cost, in a fixed key order.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/metrics.h"
#include "scene/scene.h"

namespace testbed::outputs {

// metrics.json content; keys in a fixed order, no wall-clock values (same run, same bytes).
nlohmann::ordered_json MetricsJson(const scene::Scene& scene, const engine::RunMetrics& metrics);

}  // namespace testbed::outputs
