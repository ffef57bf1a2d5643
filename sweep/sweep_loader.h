// Reads a sweep file (docs/sweep-format.md) into a SweepDefinition, strictly like a scene:
// unknown keys, scene keys the schema lacks, impossible distributions and invalid grid
// points are config::SceneErrors naming the sweep file, line, column and key. Every
// combination of grid point, group value and method is materialised with the first
// sample, and every sample with the first of those, before anything runs.
#pragma once

#include <functional>
#include <string>

#include "sweep/sweep_definition.h"

namespace testbed::sweep {

// Reads the base scene's bytes from its resolved path (throws config::SceneError).
using ReadFile = std::function<std::string(const std::string& path)>;

SweepDefinition LoadSweep(const std::string& path);

// From the sweep file's text; `file_label` names it in errors and resolves the base
// scene's relative path; `read` reads the base scene (a file by default).
SweepDefinition LoadSweepFromString(const std::string& text, const std::string& file_label, const ReadFile& read = {});

// Materialises every run the loader checks (see above); throws config::SceneError at the
// sweep entry that made a run invalid. LoadSweep* call it; exposed for the fuzz target,
// which stops before it.
void CheckRuns(const SweepDefinition& sweep);

// LoadSweepFromString without CheckRuns.
SweepDefinition ParseSweep(const std::string& text, const std::string& file_label, const ReadFile& read = {});

}  // namespace testbed::sweep
