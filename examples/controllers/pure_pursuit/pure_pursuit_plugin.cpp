// An example controller plug-in: pure pursuit of the goal with time-to-collision braking.
// It is the in-tree law `type: pure_pursuit` (controllers/pure_pursuit_controller.cpp) with
// the same floating-point operations in the same order, so a run with either writes the
// same inputs. Copy this folder to start your own law: change Params, ParseParams and
// Compute below ("change the law here"), and the name in the table at the end.
//
// The C interface is plugin/controller_plugin.h (docs/controllers.md is its manual). Rules:
// - Nothing may throw across it: every entry point catches everything and reports errors
//   through the message buffer it is given.
// - Instances of one plug-in run on several threads at once (a sweep): keep all mutable
//   state in the instance (struct Instance), never in globals or function statics.

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "plugin/controller_plugin.h"

namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;  // std::numbers::pi (C++20)
constexpr double kInf = std::numeric_limits<double>::infinity();

// The law's parameters, with their defaults (the scene's `params` overrides them).
struct Params {
  double lookahead = 1.0;     // m: the shortest distance the pursued arc is drawn over
  double cruise_speed = 1.0;  // m/s: target speed far from the goal
  double slow_radius = 1.0;   // m: within it the target speed falls with the goal distance
  double speed_gain = 2.0;    // 1/s: a = speed_gain * (v* - v)
  double steer_gain = 5.0;    // 1/s: omega = steer_gain * (phi* - phi)
  double ttc_brake = 1.5;     // s: target speed 0 while the time to collision is below this
  double margin = 0.1;        // m: added to the two bounding radii in the time to collision
};

// One run's state: the parameters and whatever the law remembers between steps.
struct Instance {
  Params params;
  long braking_steps = 0;  // control steps spent braking (the run value braking_steps)
};

// What the plug-in writes besides (a, omega): the testbed names them plugin.ttc etc. They
// must stay valid until destroy; constant arrays are fine (they are never written).
const char* const kStepColumns[] = {"ttc", "braking"};
const char* const kRunValues[] = {"braking_steps"};

// printf into the testbed's message buffer, truncated to its capacity.
void Say(char* buffer, uint32_t capacity, const char* format, ...) {
  if (buffer == nullptr || capacity == 0) return;
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, capacity, format, args);
  va_end(args);
}

// One parameter: its key, unit, where it goes, and whether 0 is allowed (else it must be > 0).
struct ParamInfo {
  const char* key;
  const char* unit;
  double Params::*field;
  bool zero_allowed;
};

const ParamInfo kParams[] = {
    {"lookahead", "m", &Params::lookahead, false},      {"cruise_speed", "m/s", &Params::cruise_speed, false},
    {"slow_radius", "m", &Params::slow_radius, false},  {"speed_gain", "1/s", &Params::speed_gain, false},
    {"steer_gain", "1/s", &Params::steer_gain, false},  {"ttc_brake", "s", &Params::ttc_brake, true},
    {"margin", "m", &Params::margin, true},
};

// Reads the scene's `params` (a JSON object) over the defaults. Returns false with a
// message for an unknown key, a value that is not a number or one out of bounds.
bool ParseParams(const char* json_text, Params* params, char* error, uint32_t capacity) {
  const nlohmann::json json = nlohmann::json::parse(json_text ? json_text : "{}");
  if (!json.is_object()) {
    Say(error, capacity, "params must be a map, found %s", json.type_name());
    return false;
  }
  for (const auto& [key, value] : json.items()) {
    const ParamInfo* info = nullptr;
    for (const ParamInfo& p : kParams) {
      if (key == p.key) info = &p;
    }
    if (info == nullptr) {
      std::string known;
      for (const ParamInfo& p : kParams) known += (known.empty() ? "" : ", ") + std::string(p.key);
      Say(error, capacity, "unknown parameter '%s' (known: %s)", key.c_str(), known.c_str());
      return false;
    }
    if (!value.is_number()) {  // true/false, strings, lists and maps are not numbers
      Say(error, capacity, "%s must be a number (%s), found %s", info->key, info->unit, value.dump().c_str());
      return false;
    }
    const double v = value.get<double>();
    if (info->zero_allowed ? !(v >= 0.0) : !(v > 0.0)) {
      Say(error, capacity, "%s must be %s 0 (%s), found %g", info->key, info->zero_allowed ? ">=" : ">", info->unit, v);
      return false;
    }
    params->*(info->field) = v;
  }
  return true;
}

// When a disc at (px, py) (relative, m) moving at (wx, wy) (relative, m/s) first comes
// within R (m): 0 when it already is, +inf when it never does.
double ContactTime(double px, double py, double wx, double wy, double R) {
  const double c = (px * px + py * py) - R * R;
  if (c <= 0.0) return 0.0;
  const double a = wx * wx + wy * wy;
  const double b = px * wx + py * wy;
  const double disc = b * b - a * c;
  if (b >= 0.0 || a == 0.0 || disc < 0.0) return kInf;
  return (-b - std::sqrt(disc)) / a;
}

// The least time (s) until a shown obstacle, at its shown velocity, meets the disc bounding
// the robot's body (grown by `margin`, m) with the robot moving straight at its speed.
double TimeToCollision(const testbed_observation& o, double margin) {
  const double hx = std::cos(o.theta), hy = std::sin(o.theta);  // heading
  const double k = o.body_length / 2 - o.body_rear_overhang;    // rear axle to body centre
  const double cx = o.x + k * hx, cy = o.y + k * hy;            // body centre
  const double radius = 0.5 * std::hypot(o.body_length, o.body_width);
  const double vx = o.v * hx, vy = o.v * hy;                    // robot velocity
  double least = kInf;
  for (uint32_t i = 0; i < o.obstacle_count; ++i) {
    const testbed_obstacle& ob = *testbed_obstacle_at(&o, i);
    const double R = radius + ob.bounding_radius + margin;
    least = std::min(least, ContactTime(ob.x - cx, ob.y - cy, ob.vx - vx, ob.vy - vy, R));
  }
  return least;
}

// One control step: change the law here.
void Compute(Instance& s, const testbed_observation& o, testbed_result& r) {
  const Params& c = s.params;
  // Steer along the arc through the goal, drawn over at least `lookahead`.
  const double dx = o.goal_x - o.x, dy = o.goal_y - o.y;
  const double distance = std::hypot(dx, dy);
  const double alpha = std::remainder(std::atan2(dy, dx) - o.theta, 2.0 * kPi);
  const double reach = std::max(distance, c.lookahead);
  const double phi_target = std::clamp(std::atan(2.0 * o.wheelbase * std::sin(alpha) / reach), -o.max_steer, o.max_steer);
  // Cruise, slow down near the goal, stop there; brake to a stop while a collision is near.
  const double ttc = TimeToCollision(o, c.margin);
  const bool braking = ttc < c.ttc_brake;
  double v_target = distance < o.goal_tolerance ? 0.0 : c.cruise_speed * std::min(1.0, distance / c.slow_radius);
  if (braking) v_target = 0.0;
  // Proportional loops on speed and steering angle, within the input limits.
  r.a = std::clamp(c.speed_gain * (v_target - o.v), -o.max_accel, o.max_accel);
  r.omega = std::clamp(c.steer_gain * (phi_target - o.phi), -o.max_steer_rate, o.max_steer_rate);
  r.step_values[0] = ttc;  // may be +inf (written "inf")
  r.step_values[1] = braking ? 1.0 : 0.0;
  if (braking) ++s.braking_steps;
  r.run_values[0] = static_cast<double>(s.braking_steps);
}

// --- The C entry points: translate to and from the code above, catch everything. ---

void* Create(const char* params_json, testbed_declaration* declaration, char* error, uint32_t capacity) {
  try {
    Params params;
    if (!ParseParams(params_json, &params, error, capacity)) return nullptr;
    if (declaration != nullptr) {
      declaration->step_column_count = 2;
      declaration->step_columns = kStepColumns;
      declaration->run_value_count = 1;
      declaration->run_values = kRunValues;
    }
    return new Instance{params};
  } catch (const nlohmann::json::parse_error& e) {
    Say(error, capacity, "params are not valid JSON: %s", e.what());
  } catch (const std::exception& e) {  // std::bad_alloc, ...
    Say(error, capacity, "cannot create: %s", e.what());
  } catch (...) {
    Say(error, capacity, "cannot create: unknown error");
  }
  return nullptr;
}

int ComputeStep(void* instance, const testbed_observation* observation, testbed_result* result) {
  try {
    // The testbed's structs may be longer than this plug-in's (a newer minor), never shorter.
    if (observation->size < sizeof(testbed_observation) || observation->obstacle_stride < sizeof(testbed_obstacle)) {
      Say(result->error, result->error_capacity, "the testbed's observation is older than this plug-in's");
      return 1;
    }
    Compute(*static_cast<Instance*>(instance), *observation, *result);
    return 0;
  } catch (const std::exception& e) {
    Say(result->error, result->error_capacity, "%s", e.what());
  } catch (...) {
    Say(result->error, result->error_capacity, "unknown error");
  }
  return 1;
}

void Destroy(void* instance) { delete static_cast<Instance*>(instance); }

}  // namespace

// The one exported symbol: the table of entry points.
extern "C" TESTBED_PLUGIN_EXPORT const testbed_controller_plugin_api* testbed_controller_plugin() {
  static const testbed_controller_plugin_api table = {
      sizeof(testbed_controller_plugin_api), TESTBED_PLUGIN_ABI_MAJOR, TESTBED_PLUGIN_ABI_MINOR, "pure_pursuit",
      Create, ComputeStep, Destroy};
  return &table;
}
