// What a Python controller and testbed.Env are given at a control step: the observation
// (controllers/observation.h) as a dict of numbers and numpy arrays, `obstacles` a
// structured array of the shown obstacles (docs/python.md lists every field and unit).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "controllers/observation.h"

namespace testbed::python {

// Registers the records below with numpy: once, when the module is imported.
void RegisterObservationDtypes();

// The numpy dtype of one shown obstacle: centre (2,) m, velocity (2,) m/s, footprint
// {kind 0 disc / 1 box, radius m (a box's bounding disc), half_extents (2,) m (a box's),
// yaw rad}, seen, age s.
pybind11::dtype ObstacleDtype();

// The observation as a new dict: time (s), state (5,) (x m, y m, θ rad, v m/s, φ rad),
// goal (3,) (x_d m, y_d m, tolerance m), limits, robot, control_period (s), obstacles.
pybind11::dict ObservationDict(const controllers::Observation& obs);

}  // namespace testbed::python
