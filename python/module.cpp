// The native part of the Python package `testbed` (python/testbed/__init__.py is the
// public face): scenes, runs with the scene's law or a Python callable, stepped runs, and
// sweeps with Python methods, on the libraries the command line uses.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/run_directory.h"
#include "config/key_path.h"
#include "config/overrides.h"
#include "engine/simulation.h"
#include "python/env.h"
#include "python/observation_dict.h"
#include "python/python_errors.h"
#include "python/python_law.h"
#include "python/python_scene.h"
#include "python/result_arrays.h"
#include "scene/law_loader.h"
#include "sweep/summary_files.h"
#include "sweep/sweep_loader.h"
#include "sweep/sweep_merge.h"
#include "sweep/sweep_runner.h"

namespace testbed::python {
namespace {
namespace py = pybind11;

std::vector<config::Override> Overrides(const py::dict& set, const py::list& unset) {
  std::vector<config::Override> out;
  for (const auto& [key, value] : set) {
    const std::string k = py::str(key).cast<std::string>();
    out.push_back(config::Set(k + "=" + YamlValueText(value), "set['" + k + "']"));
  }
  for (const py::handle key : unset) {
    const std::string k = py::str(key).cast<std::string>();
    out.push_back(config::Unset(k, "unset['" + k + "']"));
  }
  return out;
}

// testbed.run: the scene's law (controller None) or the Python callable as its nominal law.
py::dict Run(const PythonScene& scene, const py::object& controller, const std::optional<std::string>& out,
             const std::optional<std::string>& name, const std::string& assets) {
  std::shared_ptr<const controllers::Controller> law;
  std::optional<scene::ValidScene> rewritten;
  if (controller.is_none()) {
    py::gil_scoped_release unlocked;
    law = scene::LoadLaw(scene.valid());  // a plug-in that does not load: SceneError, nothing run
  } else {
    auto python = std::make_shared<PythonLaw>(controller);
    rewritten.emplace(WithPythonLaw(scene.valid(), name.value_or(python->name())));
    law = std::move(python);
  }
  const scene::ValidScene& valid = rewritten ? *rewritten : scene.valid();
  std::unique_ptr<app::RunDirectory> dir;
  if (out) dir = std::make_unique<app::RunDirectory>(valid, *out, assets);  // refused: InputError, nothing run
  engine::RunResult result;
  {
    py::gil_scoped_release unlocked;
    result = engine::RunScene(valid, dir ? dir->recorder() : nullptr, law);
    if (dir) dir->Write(result, app::ProgressBar::Mode::kOff);
  }
  return ResultDict(valid, result, out);
}

// Adds the Python methods (name, callable) to a loaded sweep, each run's controller
// `{type: python, name, the base scene's safety_filter}`; the first run of each is made
// now, so that a scene the method cannot make is a SceneError before anything runs.
void AddPythonMethods(sweep::SweepDefinition* s, const std::vector<std::pair<std::string, py::object>>& methods) {
  std::string error;
  const config::KeyPath controller_path = config::ParseKeyPath("controller", 1, &error);
  for (const auto& [name, callable] : methods) {
    for (const sweep::Method& m : s->methods) {
      if (m.name == name) throw config::InputError("sweep: method '" + name + "' is already one of " + s->file + "'s");
    }
    if (name.empty() || name.find_first_of(",\n\r\"") != std::string::npos || name.size() > 64) {
      throw config::InputError("sweep: method name '" + name + "': 1 to 64 characters, no comma, quote or newline");
    }
    auto law = std::make_shared<PythonLaw>(callable);
    config::Source place;
    place.label = std::make_shared<const std::string>("methods['" + name + "']");
    place.option = true;
    sweep::Method m;
    m.name = name;
    m.place = place;
    m.sets.push_back({"controller", controller_path, place,
                      PythonController(s->base_document.Find("controller"), law->name(), place)});
    m.law = std::move(law);
    s->methods.push_back(std::move(m));
  }
  sweep::ListColumns(s);
  for (std::int64_t m = static_cast<std::int64_t>(s->methods.size() - methods.size());
       m < static_cast<std::int64_t>(s->methods.size()); ++m) {
    sweep::Materialize(*s, m);
  }
}

py::dict SweepRun(const std::string& path, const std::vector<std::pair<std::string, py::object>>& methods,
                  const std::string& out, int threads, const std::string& shard, bool resume, bool plots) {
  sweep::SweepDefinition s;
  {
    py::gil_scoped_release unlocked;
    s = sweep::LoadSweep(path);
  }
  AddPythonMethods(&s, methods);
  sweep::RunOptions o;
  o.out = out;
  o.threads = threads;
  o.shard = sweep::ParseShard(shard);
  o.resume = resume;
  o.finish = [&](const sweep::RunReport&) { sweep::WriteSummaryFiles(sweep::ManifestOf(s, o.shard), o.out, plots); };
  sweep::RunReport report;
  {
    py::gil_scoped_release unlocked;
    report = sweep::RunSweep(s, o);
  }
  py::dict r;
  r["name"] = s.name;
  r["runs"] = report.shard_runs;
  r["resumed"] = report.resumed;
  r["ran"] = report.ran;
  r["wall_s"] = report.wall_s;
  return r;
}

// Loads the sweep and adds the methods as SweepRun would, running nothing.
void SweepCheck(const std::string& path, const std::vector<std::pair<std::string, py::object>>& methods) {
  sweep::SweepDefinition s;
  {
    py::gil_scoped_release unlocked;
    s = sweep::LoadSweep(path);
  }
  AddPythonMethods(&s, methods);
}

std::string SweepName(const std::string& path) {
  py::gil_scoped_release unlocked;
  return sweep::LoadSweep(path, sweep::Laws::kLeave).name;
}

void SweepMerge(const std::vector<std::string>& dirs, const std::string& out, bool plots) {
  py::gil_scoped_release unlocked;
  const std::vector<std::filesystem::path> shards(dirs.begin(), dirs.end());
  sweep::MergeShards(shards, out, [plots](const sweep::SweepManifest& merged, const std::filesystem::path& dir) {
    sweep::WriteSummaryFiles(merged, dir, plots);
  });
}

}  // namespace
}  // namespace testbed::python

PYBIND11_MODULE(_testbed, m) {
  namespace py = pybind11;
  using namespace testbed::python;
  m.doc() = "The native part of the testbed package (use `import testbed`; docs/python.md)";
  RegisterErrors(m);
  RegisterObservationDtypes();
  m.attr("__version__") = TESTBED_VERSION;
  m.attr("obstacle_dtype") = ObstacleDtype();

  py::class_<PythonScene>(m, "Scene", "A scene, loaded and checked once (testbed.load_scene)")
      .def_property_readonly("name", [](const PythonScene& s) { return s.valid()->name; })
      .def_property_readonly("hash", &PythonScene::Hash, "scene_hash, as metrics.json writes it")
      .def_property_readonly("source", [](const PythonScene& s) { return s.valid()->source_path; })
      .def("get", &PythonScene::Get, py::arg("key"), "The value at a dotted key (defaults included)")
      .def(
          "export", [](const PythonScene& s) { return py::make_tuple(s.ExportText(), s.Hash()); },
          "(canonical YAML text, scene_hash), as `testbed export` gives them")
      .def("_with_changes", [](const PythonScene& s, const py::dict& set,
                               const py::list& unset) { return s.WithChanges(Overrides(set, unset)); })
      .def("__repr__",
           [](const PythonScene& s) { return "<testbed.Scene '" + s.valid()->name + "' " + s.Hash() + ">"; });
  m.def("_load_scene", [](const std::string& source, bool is_text, const py::dict& set, const py::list& unset) {
    return PythonScene(source, is_text, Overrides(set, unset));
  });
  m.def("_run", &Run);
  py::class_<Env>(m, "_Env")
      .def(py::init<const PythonScene&, std::optional<std::string>, std::string, std::string>())
      .def("reset", &Env::Reset, py::arg("seed") = py::none())  // a Python int, checked
      .def("step", &Env::Step)
      .def("result", &Env::Result);
  m.def("_sweep_run", &SweepRun);
  m.def("_sweep_name", &SweepName);
  m.def("_sweep_check", &SweepCheck);
  m.def("_sweep_merge", &SweepMerge);
}
