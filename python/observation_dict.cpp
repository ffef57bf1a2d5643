#include "python/observation_dict.h"

#include <pybind11/numpy.h>

#include <cstdint>

namespace testbed::python {
namespace py = pybind11;

struct FootprintRecord {
  std::uint8_t kind;       // 0 disc, 1 box
  double radius;           // m
  double half_extents[2];  // m
  double yaw;              // rad
};

struct ObstacleRecord {
  double centre[2];    // m
  double velocity[2];  // m/s
  FootprintRecord footprint;
  bool seen;
  double age;  // s
};

namespace {

py::array_t<double> Vector(const double* values, py::ssize_t n) {
  py::array_t<double> a(n);
  std::copy(values, values + n, a.mutable_data());
  return a;
}

}  // namespace

void RegisterObservationDtypes() {
  PYBIND11_NUMPY_DTYPE(FootprintRecord, kind, radius, half_extents, yaw);
  PYBIND11_NUMPY_DTYPE(ObstacleRecord, centre, velocity, footprint, seen, age);
}

py::dtype ObstacleDtype() { return py::dtype::of<ObstacleRecord>(); }

py::dict ObservationDict(const controllers::Observation& obs) {
  py::dict d;
  d["time"] = obs.time;
  d["state"] = Vector(obs.state.data(), controllers::StateVector::RowsAtCompileTime);
  const double goal[3] = {obs.goal.x(), obs.goal.y(), obs.goal_tolerance};
  d["goal"] = Vector(goal, 3);
  py::dict limits;
  limits["max_accel"] = obs.limits.max_accel;
  limits["max_steer_rate"] = obs.limits.max_steer_rate;
  limits["max_speed"] = obs.limits.max_speed;
  limits["max_steer"] = obs.limits.max_steer;
  d["limits"] = limits;
  py::dict robot;
  robot["wheelbase"] = obs.robot.wheelbase;
  robot["track"] = obs.robot.track;
  robot["wheel_radius"] = obs.robot.wheel_radius;
  robot["body_length"] = obs.robot.body_length;
  robot["body_width"] = obs.robot.body_width;
  robot["body_height"] = obs.robot.body_height;
  robot["body_rear_overhang"] = obs.robot.body_rear_overhang;
  d["robot"] = robot;
  d["control_period"] = obs.control_period;
  py::array_t<ObstacleRecord> obstacles(static_cast<py::ssize_t>(obs.obstacles.size()));
  ObstacleRecord* r = obstacles.mutable_data();
  for (const controllers::ObstacleObservation& o : obs.obstacles) {
    *r = ObstacleRecord{};
    r->centre[0] = o.centre.x();
    r->centre[1] = o.centre.y();
    r->velocity[0] = o.velocity.x();
    r->velocity[1] = o.velocity.y();
    r->footprint.kind = o.footprint.kind == controllers::ObstacleFootprint::Kind::kBox ? 1 : 0;
    r->footprint.radius = controllers::FootprintDiscRadius(o.footprint);  // a box's: its bounding disc's
    r->footprint.half_extents[0] = o.footprint.half_extents.x();
    r->footprint.half_extents[1] = o.footprint.half_extents.y();
    r->footprint.yaw = o.footprint.yaw;
    r->seen = o.seen;
    r->age = o.age;
    ++r;
  }
  d["obstacles"] = obstacles;
  return d;
}

}  // namespace testbed::python
