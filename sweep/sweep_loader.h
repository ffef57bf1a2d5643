// Reads a sweep file (docs/sweep-format.md) into a SweepDefinition, strictly like a scene:
// unknown keys, empty sections, scene keys the schema lacks or that two entries set,
// impossible distributions and invalid values are config::SceneErrors naming the sweep
// file, line, column and key. What can fail on one axis is checked there (CheckRuns).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "sweep/sweep_definition.h"

namespace testbed::sweep {

// Reads the base scene's bytes from its resolved path (throws config::SceneError).
using ReadFile = std::function<std::string(const std::string& path)>;

// Whether loading builds the runs' laws (a plug-in's code runs) or leaves them (export).
enum class Laws { kLoad, kLeave };

SweepDefinition LoadSweep(const std::string& path, Laws laws = Laws::kLoad);

// From the sweep file's text; `file_label` names it in errors and resolves the base
// scene's relative path; `read` reads the base scene (a file by default). With
// Laws::kLoad, CheckRuns builds every run it checks' law and law_columns is filled.
SweepDefinition LoadSweepFromString(const std::string& text, const std::string& file_label, const ReadFile& read = {},
                                    Laws laws = Laws::kLoad);

// What loading checks, per axis (so that it costs the same for 10 runs or 2^31): the base
// point (the first grid point, group values and method, sample 0, with the rejection
// rules), each other method, each other group value and each other grid value with the
// rest at the base point, and each distribution at the ends of its support (each option
// of a choice) at the base point. Throws config::SceneError at the sweep entry that made
// a run invalid. Every other run is checked as it runs: an invalid one is its results row
// with outcome `error` and the reason. With Laws::kLoad each of those runs' law is built
// (scene::LoadLaw: a plug-in is loaded and its params probed; its problems are SceneErrors
// at the key that names it) and recorded in *sweep: the union of their run values in the
// order they appear (law_columns), the plug-ins kept loaded and their libraries' hashes.
// LoadSweep* call it; exposed for the fuzz target (which loads no law).
void CheckRuns(SweepDefinition* sweep, Laws laws = Laws::kLeave);

// Materialises every run in order and builds its law (`sweep check --every-run`), calling
// `progress` after each.
void CheckEveryRun(const SweepDefinition& sweep,
                   const std::function<void(std::int64_t done, std::int64_t total)>& progress = {});

// LoadSweepFromString without CheckRuns.
SweepDefinition ParseSweep(const std::string& text, const std::string& file_label, const ReadFile& read = {});

}  // namespace testbed::sweep
