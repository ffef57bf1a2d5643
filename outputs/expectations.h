// The `expect:` block of a scene checked against a run's metrics: one readable line per
// failed expectation, empty when all hold.
#pragma once

#include <string>
#include <vector>

#include "engine/metrics.h"
#include "scene/scene.h"

namespace testbed::outputs {

// The failed expectations of a run, one line each; a numerical failure always fails.
std::vector<std::string> CheckExpectations(const scene::ExpectConfig& expect, const engine::RunMetrics& metrics);

}  // namespace testbed::outputs
