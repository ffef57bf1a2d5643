// trajectory.csv: one row per control step with time, state, commanded and applied
// inputs, the clearance (the least over obstacles), each obstacle's centre and clearance,
// the law's own columns (for SDRE and LQR the Q diagonal used and the Riccati status), the
// safety filter's and the sensing model's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "scene/scene.h"

namespace testbed::outputs {

// The one naming of an obstacle's columns: `obstacle.<name>.<field>`. Names hold no ','
// and fields no '.', so no two columns of different obstacles or fields can clash.
std::string ObstacleColumn(const std::string& obstacle, const char* field);

// The least of a sample's clearances (m); none without obstacles.
std::optional<double> LeastClearance(const engine::ControlSample& sample);

// The CSV text (header + rows). Numbers in their shortest round-trip form (NumberText);
// the clearance cell is empty in a scene without obstacles.
std::string TrajectoryCsv(const scene::Scene& scene, const engine::RunResult& run);

}  // namespace testbed::outputs
