// A run's result as Python sees it: the trajectory as a dict of named numpy columns (the
// columns of trajectory.csv, in its order and with its values: numbers as float64, label
// columns as str arrays) and the metrics as the dict metrics.json holds.
#pragma once

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "engine/simulation.h"
#include "scene/scene.h"

namespace testbed::python {

pybind11::dict TrajectoryColumns(const scene::Scene& scene, const engine::RunResult& result);
pybind11::dict MetricsDict(const scene::Scene& scene, const engine::RunMetrics& metrics);

// What testbed.Result is made of: {metrics, trajectory, out} (out: the directory written, or None).
pybind11::dict ResultDict(const scene::Scene& scene, const engine::RunResult& result,
                          const std::optional<std::string>& out);

}  // namespace testbed::python
