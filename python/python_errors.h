// The module's exceptions, carrying what the command line prints: testbed.InputError (bad
// input, exit 2 in the CLI; a ValueError), testbed.SceneError (an InputError placed at a
// file, line, column and key), testbed.RunError (a run that failed, exit 1; a
// RuntimeError), and RuntimeError saying a bug is one (exit 3).
#pragma once

#include <pybind11/pybind11.h>

namespace testbed::python {

// Adds the exception classes to `m` and translates the C++ exceptions into them.
void RegisterErrors(pybind11::module_& m);

}  // namespace testbed::python
