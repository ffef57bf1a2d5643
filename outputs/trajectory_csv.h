// trajectory.csv: one row per control step with time, state, commanded and applied
// inputs, obstacle centres, the Q diagonal used and the Riccati status.
#pragma once

#include <string>
#include <vector>

#include "engine/scene.h"
#include "engine/simulation.h"

namespace testbed::outputs {

// The CSV text (header + rows). Numbers use a fixed %.10g format: same run, same bytes.
std::string TrajectoryCsv(const engine::Scene& scene, const std::vector<engine::ControlSample>& trajectory);

}  // namespace testbed::outputs
