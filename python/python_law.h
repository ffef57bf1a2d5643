// A Python callable as a run's nominal law: called once per control step with the
// observation (observation_dict.h), it returns (a, ω) or (a, ω, {diagnostics}). A class is
// instantiated once per run (its instances keep their own state); any other callable is
// called as it is. Its step diagnostics are the names it declares in a `diagnostics`
// attribute, written as "python.NAME". The interpreter's lock is taken per step, so runs
// may be simulated with it released (a sweep's threads).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"

namespace testbed::python {

// "module.qualname" of a callable (or its class), as outputs name the law.
std::string CallableName(const pybind11::handle& law);

class PythonLaw final : public controllers::Controller {
 public:
  // Throws testbed.InputError (config::InputError) when `law` is not callable or its
  // `diagnostics` are not distinct names of 1 to 64 of a-z, 0-9 and '_'.
  explicit PythonLaw(pybind11::object law);
  ~PythonLaw() override;

  const std::string& name() const { return name_; }
  std::unique_ptr<controllers::ControllerState> MakeState() const override;
  const controllers::LawDiagnostics& Diagnostics() const override { return diagnostics_; }

 protected:
  // Throws controllers::LawError with the Python traceback when the callable raises, and
  // when what it returns is not two finite numbers and the declared diagnostics.
  controllers::ControlOutput DoCompute(const controllers::Observation& obs,
                                       controllers::ControllerState* state) const override;

 private:
  // The input (and step values) of what the callable returned; throws controllers::LawError.
  controllers::ControlOutput Output(const pybind11::object& returned) const;

  pybind11::object law_;  // released with the interpreter's lock held
  bool is_class_ = false;
  std::string name_;
  std::vector<std::string> declared_;
  controllers::LawDiagnostics diagnostics_;
};

// The text of the Python exception being handled (its traceback, as Python prints it).
std::string TracebackText(pybind11::error_already_set& e);

}  // namespace testbed::python
