#include "python/python_law.h"

#include <cmath>

#include "config/config_issue.h"
#include "controllers/plugin_controller.h"
#include "python/observation_dict.h"

namespace testbed::python {
namespace py = pybind11;
namespace {

// A run's callable: the class's instance, or the callable itself.
class PythonState final : public controllers::ControllerState {
 public:
  explicit PythonState(py::object callable) : callable_(std::move(callable)) {}
  ~PythonState() override {
    if (!Py_IsInitialized()) {
      callable_.release();
      return;
    }
    py::gil_scoped_acquire gil;
    callable_ = py::object();
  }
  const py::object& callable() const { return callable_; }

 private:
  py::object callable_;
};

std::vector<std::string> DeclaredNames(const py::object& law) {
  std::vector<std::string> names;
  if (!py::hasattr(law, "diagnostics")) return names;
  const py::object declared = law.attr("diagnostics");
  if (py::isinstance<py::str>(declared) || !py::isinstance<py::sequence>(declared)) {
    throw config::InputError("controller " + CallableName(law) + ": `diagnostics` must be a sequence of names");
  }
  for (const py::handle item : declared) {
    if (!py::isinstance<py::str>(item)) {
      throw config::InputError("controller " + CallableName(law) + ": `diagnostics` holds " +
                               py::repr(item).cast<std::string>() + ", not a name");
    }
    const std::string name = item.cast<std::string>();
    if (const std::string why = controllers::PluginNameProblem(name, names); !why.empty()) {
      throw config::InputError("controller " + CallableName(law) + ": diagnostic '" + name + "' " + why);
    }
    names.push_back(name);
  }
  return names;
}

double FiniteNumber(const py::handle value, const std::string& what, const std::string& law) {
  double x;
  try {
    x = py::cast<double>(value);
  } catch (const py::cast_error&) {
    throw controllers::LawError("the Python controller " + law + " returned " + py::repr(value).cast<std::string>() +
                                " as " + what + ", not a number");
  }
  if (!std::isfinite(x)) {
    throw controllers::LawError("the Python controller " + law + " returned " + std::to_string(x) + " as " + what);
  }
  return x;
}

}  // namespace

std::string TracebackText(py::error_already_set& e) {
  // An exception raised in C (len() of a 0-d array) has no traceback object.
  const auto or_none = [](const py::object& o) { return o ? o : py::none(); };
  try {
    const py::object lines = py::module_::import("traceback")
                                 .attr("format_exception")(or_none(e.type()), or_none(e.value()), or_none(e.trace()));
    return py::str("").attr("join")(lines).cast<std::string>();
  } catch (const std::exception&) {  // formatting failed: pybind11's own text
    return e.what();
  }
}

std::string CallableName(const py::handle& law) {
  // A function, method or class is named itself; any other callable (an instance with
  // __call__, a functools.partial) by its class: never a repr, which holds an address.
  const bool named = PyFunction_Check(law.ptr()) || PyMethod_Check(law.ptr()) || PyType_Check(law.ptr()) ||
                     PyCFunction_Check(law.ptr());
  const py::object target = named ? py::reinterpret_borrow<py::object>(law)
                                  : py::reinterpret_borrow<py::object>(reinterpret_cast<PyObject*>(Py_TYPE(law.ptr())));
  std::string module = py::hasattr(target, "__module__") && !target.attr("__module__").is_none()
                           ? target.attr("__module__").cast<std::string>()
                           : "";
  // A script's callables, imported again by a spawned worker, live in __mp_main__ there:
  // the same law, named as in the script's own process.
  if (module == "__mp_main__") module = "__main__";
  const std::string qualname = py::hasattr(target, "__qualname__")
                                   ? py::str(target.attr("__qualname__")).cast<std::string>()
                                   : std::string(Py_TYPE(target.ptr())->tp_name);
  return module.empty() ? qualname : module + "." + qualname;
}

PythonLaw::PythonLaw(py::object law) : law_(std::move(law)) {
  if (!PyCallable_Check(law_.ptr())) {
    throw config::InputError("controller " + py::repr(law_).cast<std::string>() +
                             " is not callable: give a function (observation) -> (a, omega[, diagnostics]), "
                             "an object with __call__, or a class of them");
  }
  is_class_ = PyType_Check(law_.ptr());
  name_ = CallableName(law_);
  declared_ = DeclaredNames(law_);
  for (const std::string& n : declared_) diagnostics_.step.push_back({"python." + n});
}

PythonLaw::~PythonLaw() {
  if (!Py_IsInitialized()) {  // the interpreter is gone: nothing may be released
    law_.release();
    return;
  }
  py::gil_scoped_acquire gil;
  law_ = py::object();
}

std::unique_ptr<controllers::ControllerState> PythonLaw::MakeState() const {
  py::gil_scoped_acquire gil;
  if (!is_class_) return std::make_unique<PythonState>(law_);
  try {
    return std::make_unique<PythonState>(law_());
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_KeyboardInterrupt)) throw controllers::LawInterrupted("interrupted making " + name_);
    throw controllers::LawError("the Python controller " + name_ + " could not be made:\n" + TracebackText(e));
  }
}

controllers::ControlOutput PythonLaw::DoCompute(const controllers::Observation& obs,
                                                controllers::ControllerState* state) const {
  py::gil_scoped_acquire gil;
  try {
    return Output(static_cast<PythonState*>(state)->callable()(ObservationDict(obs)));
  } catch (py::error_already_set& e) {  // raised by the law, or by what it returned
    if (e.matches(PyExc_KeyboardInterrupt)) {
      throw controllers::LawInterrupted("interrupted in the Python controller " + name_ +
                                        " at t=" + std::to_string(obs.time) + " s");
    }
    throw controllers::LawError("the Python controller " + name_ + " raised at t=" + std::to_string(obs.time) +
                                " s:\n" + TracebackText(e));
  }
}

controllers::ControlOutput PythonLaw::Output(const py::object& r) const {
  const bool sequence = py::isinstance<py::sequence>(r) && !py::isinstance<py::str>(r) && !py::isinstance<py::bytes>(r);
  const size_t n = sequence ? py::len(r) : 0;
  if (!sequence || n < 2 || n > 3) {
    throw controllers::LawError("the Python controller " + name_ + " returned " + py::repr(r).cast<std::string>() +
                                ": expected (a, omega) or (a, omega, {diagnostics}), a tuple, list or array");
  }
  controllers::ControlOutput out;
  out.u[0] = FiniteNumber(r[py::int_(0)], "a", name_);
  out.u[1] = FiniteNumber(r[py::int_(1)], "omega", name_);
  out.u_nominal = out.u;
  const py::object values = n == 3 ? py::object(r[py::int_(2)]) : py::dict();
  if (!py::isinstance<py::dict>(values)) {
    throw controllers::LawError("the Python controller " + name_ + " returned " + py::repr(values).cast<std::string>() +
                                " as its third value: expected a dict of its `diagnostics`");
  }
  const py::dict d = values.cast<py::dict>();
  if (py::len(d) != declared_.size()) {
    throw controllers::LawError("the Python controller " + name_ + " returned diagnostics " +
                                py::repr(d).cast<std::string>() + ": expected its `diagnostics` (" +
                                std::to_string(declared_.size()) + ")");
  }
  out.step_values.reserve(declared_.size());
  for (const std::string& name : declared_) {
    const py::str key(name);
    if (!d.contains(key)) {
      throw controllers::LawError("the Python controller " + name_ + " returned no diagnostic '" + name + "'");
    }
    try {
      out.step_values.push_back(py::cast<double>(d[key]));
    } catch (const py::cast_error&) {
      throw controllers::LawError("the Python controller " + name_ + " returned " +
                                  py::repr(d[key]).cast<std::string>() + " as diagnostic '" + name + "', not a number");
    }
  }
  return out;
}

}  // namespace testbed::python
