#include "python/env.h"

#include <cmath>
#include <stdexcept>

#include "config/config_issue.h"
#include "python/observation_dict.h"
#include "python/result_arrays.h"

namespace testbed::python {
namespace py = pybind11;

// The nominal law of a stepped run: the action step() was given.
class ActionLaw final : public controllers::Controller {
 public:
  std::unique_ptr<controllers::ControllerState> MakeState() const override {
    return std::make_unique<controllers::ControllerState>();
  }
  void Set(const controllers::InputVector& u) { u_ = u; }

 protected:
  controllers::ControlOutput DoCompute(const controllers::Observation&, controllers::ControllerState*) const override {
    controllers::ControlOutput out;
    out.u = u_;
    out.u_nominal = u_;
    return out;
  }

 private:
  controllers::InputVector u_ = controllers::InputVector::Zero();
};

Env::Env(const PythonScene& scene, std::optional<std::string> out, std::string name, std::string assets)
    : base_(WithPythonLaw(scene.valid(), name)),
      out_(std::move(out)),
      assets_(std::move(assets)),
      law_(std::make_shared<ActionLaw>()) {}

Env::~Env() = default;

py::tuple Env::Reset(const py::object& seed) {
  // The new run's scene first: a refused seed leaves the run in progress as it was.
  auto valid = std::make_unique<scene::ValidScene>(base_);
  if (!seed.is_none()) {
    const std::string shown = py::repr(seed).cast<std::string>();
    if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed)) {
      throw config::InputError("reset(seed=" + shown + "): the seed is a whole number");
    }
    try {
      valid->SetSeed(seed.cast<long>());
    } catch (const py::cast_error&) {
      throw config::InputError("reset(seed=" + shown + "): out of range");
    } catch (const config::ConfigError& e) {
      throw config::InputError("reset(seed=" + shown + "): " + e.what());
    }
  }
  sim_.reset();
  dir_.reset();
  result_.reset();
  written_ = false;
  valid_ = std::move(valid);
  if (out_) dir_ = std::make_unique<app::RunDirectory>(*valid_, *out_, assets_);
  sim_ = std::make_unique<engine::Simulation>(*valid_, dir_ ? dir_->recorder() : nullptr, law_);
  if (!sim_->Pending()) End();
  return py::make_tuple(Observation(), Info());
}

py::dict Env::Observation() const {
  if (const controllers::Observation* pending = sim_->Pending()) return ObservationDict(*pending);
  // At the end nothing is pending: the last observation, at the final time and state.
  controllers::Observation last = sim_->LastObservation();
  last.time = sim_->time();
  last.state = sim_->State();
  if (result_->trajectory.empty()) last.obstacles.clear();  // ended before any was observed
  return ObservationDict(last);
}

namespace {

[[noreturn]] void UsageError(const char* message) {
  PyErr_SetString(PyExc_RuntimeError, message);
  throw py::error_already_set();
}

}  // namespace

py::tuple Env::Step(const py::handle& action) {
  if (!sim_) UsageError("Env.step() before reset()");
  if (!sim_->Pending()) UsageError("Env.step(): the run has ended; reset() starts another");
  controllers::InputVector u;
  try {
    const py::sequence a = py::reinterpret_borrow<py::sequence>(action);
    if (py::len(a) != 2) throw py::cast_error();
    u = controllers::InputVector(py::cast<double>(a[0]), py::cast<double>(a[1]));
  } catch (const py::error_already_set&) {
    throw config::InputError("Env.step(" + py::repr(action).cast<std::string>() + "): expected (a, omega)");
  } catch (const py::cast_error&) {
    throw config::InputError("Env.step(" + py::repr(action).cast<std::string>() + "): expected (a, omega)");
  }
  if (!u.allFinite()) throw config::InputError("Env.step(" + py::repr(action).cast<std::string>() + "): not finite");
  law_->Set(u);
  sim_->Control();
  const bool ended = !sim_->Pending();
  if (ended) End();
  const engine::RunMetrics& m = result_ ? result_->metrics : sim_->MetricsSoFar();
  const controllers::StateVector s = sim_->State();
  const scene::Scene& scene = *valid_;
  const bool at_goal =
      std::hypot(s[0] - scene.goal.position.x(), s[1] - scene.goal.position.y()) < scene.goal.tolerance;
  const bool collision_stop = ended && m.stopped_early && !m.numerical_failure;
  const bool terminated = at_goal || collision_stop;
  const bool truncated = ended && !collision_stop;
  return py::make_tuple(Observation(), 0.0, terminated, truncated, Info());
}

void Env::End() {
  if (result_) return;
  result_ = sim_->Finish();
  if (!dir_) return;
  const std::unique_ptr<app::RunDirectory> dir = std::move(dir_);  // written once, or not at all
  dir->Write(*result_, app::ProgressBar::Mode::kOff);
  written_ = true;
}

py::dict Env::Info() const {
  const engine::RunMetrics& m = result_ ? result_->metrics : sim_->MetricsSoFar();
  const scene::Scene& scene = *valid_;
  const controllers::StateVector s = sim_->State();
  py::dict info;
  info["time"] = sim_->time();
  info["distance_to_goal"] = std::hypot(s[0] - scene.goal.position.x(), s[1] - scene.goal.position.y());
  info["collision"] = m.collision;
  info["min_clearance"] = std::isfinite(m.min_clearance)
                              ? py::object(py::float_(m.min_clearance))
                              : py::object(py::none());  // no obstacles: null, as metrics.json
  info["reach_time"] = m.reach_time ? py::object(py::float_(*m.reach_time)) : py::object(py::none());
  info["control_steps"] = m.control_steps;
  info["numerical_failure"] = m.numerical_failure ? py::object(py::str(*m.numerical_failure)) : py::object(py::none());
  info["stopped_early"] = m.stopped_early;
  info["ended"] = sim_->Pending() == nullptr;
  if (result_) info["metrics"] = MetricsDict(scene, result_->metrics);
  return info;
}

py::dict Env::Result() {
  if (!sim_) UsageError("Env.result() before reset()");
  End();
  return ResultDict(*valid_, *result_, written_ ? out_ : std::nullopt);
}

}  // namespace testbed::python
