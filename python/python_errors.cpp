#include "python/python_errors.h"

#include <new>
#include <stdexcept>
#include <string>

#include "config/config_issue.h"
#include "config/scene_error.h"
#include "controllers/controller.h"

namespace testbed::python {
namespace py = pybind11;
namespace {

// Owned for the interpreter's life (never released: they outlive every call).
PyObject* input_error = nullptr;
PyObject* scene_error = nullptr;
PyObject* run_error = nullptr;

void RaiseSceneError(const config::SceneError& e) {
  py::object type = py::reinterpret_borrow<py::object>(scene_error);
  py::object exc = type(e.what());
  exc.attr("file") = e.file();
  exc.attr("line") = e.from_option() ? py::object(py::none()) : py::object(py::int_(e.line()));
  exc.attr("column") = e.column();
  exc.attr("key") = e.key();
  exc.attr("message") = e.message();
  PyErr_SetObject(scene_error, exc.ptr());
}

}  // namespace

void RegisterErrors(py::module_& m) {
  input_error = PyErr_NewExceptionWithDoc("testbed.InputError",
                                          "Bad input (the command line's exit 2): nothing was run or written.",
                                          PyExc_ValueError, nullptr);
  scene_error = PyErr_NewExceptionWithDoc(
      "testbed.SceneError",
      "A problem with a scene or sweep where it was written: file, line (None for a set/unset "
      "entry), column, key, message; str() is what the command line prints.",
      input_error, nullptr);
  run_error = PyErr_NewExceptionWithDoc("testbed.RunError",
                                        "A run that failed (the command line's exit 1), e.g. a controller that raised.",
                                        PyExc_RuntimeError, nullptr);
  m.add_object("InputError", py::reinterpret_borrow<py::object>(input_error));
  m.add_object("SceneError", py::reinterpret_borrow<py::object>(scene_error));
  m.add_object("RunError", py::reinterpret_borrow<py::object>(run_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;  // a Python exception: pybind11's own translator restores it
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw;  // pybind11's: MemoryError
    } catch (const config::SceneError& e) {
      RaiseSceneError(e);
    } catch (const config::InputError& e) {
      PyErr_SetString(input_error, e.what());
    } catch (const controllers::LawInterrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());  // Ctrl-C stays Ctrl-C
    } catch (const std::logic_error& e) {
      PyErr_SetString(PyExc_RuntimeError,
                      (std::string("internal error (a bug in the testbed; please report it): ") + e.what()).c_str());
    } catch (const std::exception& e) {
      PyErr_SetString(run_error, e.what());
    }
  });
}

}  // namespace testbed::python
