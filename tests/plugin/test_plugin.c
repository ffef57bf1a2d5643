/* A plug-in for the tests, written in C (so the interface is proven to be C): its law is a
 * constant input, and its step values echo what it was shown, so a test can check every
 * field of the observation that crossed. What it does wrong is chosen by its params (the
 * JSON text is searched for a marker) or, for the load errors, at compile time:
 *   TEST_ABI_MAJOR=2   another ABI major
 *   TEST_NO_ENTRY      no testbed_controller_plugin()
 *   TEST_INCOMPLETE    no compute entry point
 * Params markers: "reject" (create fails), "fail" (compute fails at t >= 0.5 s), "nan"
 * (a non-finite input), "bad_name" (declares an invalid column name). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plugin/controller_plugin.h"

/* The variants leave some entry points unreferenced. */
#define MAYBE_UNUSED __attribute__((unused))

#ifndef TEST_ABI_MAJOR
#define TEST_ABI_MAJOR TESTBED_PLUGIN_ABI_MAJOR
#endif

typedef struct instance {
  int fail;
  int nan;
  double calls;
} instance;

static const char* const kSteps[] = {"time", "x", "theta", "goal_x", "goal_tolerance", "max_accel", "max_steer_rate",
                                     "max_speed", "max_steer", "control_period", "wheelbase", "body_length",
                                     "obstacles", "first_x", "first_vy", "first_bounding", "first_seen", "first_age"};
static const char* const kBadSteps[] = {"Bad-Name"};
static const char* const kRuns[] = {"calls"};

MAYBE_UNUSED static void* create(const char* params, testbed_declaration* d, char* error, uint32_t capacity) {
  instance* self;
  if (strstr(params, "reject")) {
    snprintf(error, capacity, "params rejected: %s", params);
    return NULL;
  }
  self = (instance*)calloc(1, sizeof *self);
  if (!self) {
    snprintf(error, capacity, "out of memory");
    return NULL;
  }
  self->fail = strstr(params, "fail") != NULL;
  self->nan = strstr(params, "nan") != NULL;
  if (strstr(params, "bad_name")) {
    d->step_column_count = 1;
    d->step_columns = kBadSteps;
  } else {
    d->step_column_count = sizeof kSteps / sizeof kSteps[0];
    d->step_columns = kSteps;
  }
  d->run_value_count = 1;
  d->run_values = kRuns;
  return self;
}

MAYBE_UNUSED static int compute(void* p, const testbed_observation* o, testbed_result* r) {
  instance* self = (instance*)p;
  double* s = r->step_values;
  const testbed_obstacle* first = o->obstacle_count > 0 ? testbed_obstacle_at(o, 0) : NULL;
  if (self->fail && o->time >= 0.5) {
    snprintf(r->error, r->error_capacity, "deliberate failure at %.2f s", o->time);
    return 1;
  }
  self->calls += 1;
  r->run_values[0] = self->calls;
  r->a = self->nan ? NAN : 0.5;
  r->omega = 0.1;
  s[0] = o->time;
  s[1] = o->x;
  s[2] = o->theta;
  s[3] = o->goal_x;
  s[4] = o->goal_tolerance;
  s[5] = o->max_accel;
  s[6] = o->max_steer_rate;
  s[7] = o->max_speed;
  s[8] = o->max_steer;
  s[9] = o->control_period;
  s[10] = o->wheelbase;
  s[11] = o->body_length;
  s[12] = o->obstacle_count;
  if (first) {
    s[13] = first->x;
    s[14] = first->vy;
    s[15] = first->bounding_radius;
    s[16] = first->seen;
    s[17] = first->age;
  }
  return 0;
}

MAYBE_UNUSED static void destroy(void* p) { free(p); }

#ifndef TEST_NO_ENTRY
TESTBED_PLUGIN_EXPORT const testbed_controller_plugin_api* testbed_controller_plugin(void) {
  static const testbed_controller_plugin_api api = {sizeof(testbed_controller_plugin_api), TEST_ABI_MAJOR,
                                                    TESTBED_PLUGIN_ABI_MINOR, "test",
#ifdef TEST_INCOMPLETE
                                                    create, NULL, destroy};
#else
                                                    create, compute, destroy};
#endif
  return &api;
}
#else
TESTBED_PLUGIN_EXPORT int not_a_testbed_plugin(void) { return 0; }
#endif
