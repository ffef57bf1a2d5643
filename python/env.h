// testbed.Env: a run stepped from Python, shaped like gymnasium's Env without depending on
// it. reset() starts the scene's run (engine::Simulation) and gives the first observation;
// step(action) is one control step with that action as the nominal law's input (the
// scene's filter, delay and saturation still apply) and the simulation up to the next one.
// The run is the one run(controller=...) gives for the same actions, byte for byte.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>

#include "app/run_directory.h"
#include "controllers/controller.h"
#include "engine/simulation.h"
#include "python/python_scene.h"

namespace testbed::python {

class ActionLaw;

class Env {
 public:
  // `name` is how outputs name the law (controller.name); with `out`, every run writes the
  // outputs `testbed run` writes there when it ends (or when result() ends it).
  Env(const PythonScene& scene, std::optional<std::string> out, std::string name, std::string assets);
  ~Env();

  // Starts a new run (the scene's seed, or `seed` for its sensing): (observation, info).
  pybind11::tuple Reset(const pybind11::object& seed);
  // (observation, reward 0.0, terminated, truncated, info); throws testbed.InputError for an
  // action that is not two finite numbers, RuntimeError before reset() or after the run
  // ended (info["ended"]; reset() itself may give an ended run: a collision stop at t = 0).
  pybind11::tuple Step(const pybind11::handle& action);
  // Ends the run now if it has not ended (and writes its outputs with `out`); its result as
  // {metrics, trajectory, out}.
  pybind11::dict Result();

 private:
  pybind11::dict Observation() const;
  pybind11::dict Info() const;
  void End();

  scene::ValidScene base_;
  std::optional<std::string> out_;
  std::string assets_;
  std::shared_ptr<ActionLaw> law_;
  std::unique_ptr<scene::ValidScene> valid_;  // this run's (its seed)
  std::unique_ptr<app::RunDirectory> dir_;
  std::unique_ptr<engine::Simulation> sim_;
  std::optional<engine::RunResult> result_;
  bool written_ = false;  // this run's outputs are in out_
};

}  // namespace testbed::python
