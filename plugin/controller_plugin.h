/* A controller plug-in's C interface: a shared library exporting one function,
 * testbed_controller_plugin(), that returns its entry points (create, compute, destroy).
 * Plain C so that a plug-in built with another compiler or standard library loads.
 * Versioned: every struct begins with its size and fields are only ever appended (a
 * minor bump, which older plug-ins ignore); a different major is refused. docs/controllers.md
 * is the manual. Installed as <testbed/plugin/controller_plugin.h>. */
#ifndef TESTBED_PLUGIN_CONTROLLER_PLUGIN_H_
#define TESTBED_PLUGIN_CONTROLLER_PLUGIN_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define TESTBED_PLUGIN_ABI_MAJOR 1
#define TESTBED_PLUGIN_ABI_MINOR 0

/* One obstacle as the controller is shown it (through the scene's sensing model). World
 * frame: x east, y north, angles counter-clockwise from +x. */
typedef struct testbed_obstacle {
  uint32_t size;          /* sizeof(testbed_obstacle) of the testbed that filled it */
  double x, y;            /* centre (m) */
  double vx, vy;          /* velocity (m/s) */
  int32_t is_box;         /* 0: a disc of `radius`; 1: a box of half extents (half_x, half_y) turned by yaw */
  double radius;          /* disc radius (m) */
  double half_x, half_y;  /* box half extents along its own axes (m) */
  double yaw;             /* box orientation (rad) */
  double bounding_radius; /* radius of the disc bounding the footprint about its centre (m) */
  int32_t seen;           /* 1: measured this step; 0: an older measurement, held or extrapolated */
  double age;             /* time since the measurement shown was taken (s) */
} testbed_obstacle;

/* What the controller sees at one control step. */
typedef struct testbed_observation {
  uint32_t size;                   /* sizeof(testbed_observation) of the testbed that filled it */
  double time;                     /* s since the start */
  double x, y, theta, v, phi;      /* measured state: rear-axle midpoint (m), heading (rad),
                                      speed (m/s), steering angle (rad) */
  double goal_x, goal_y;           /* goal (m) */
  double goal_tolerance;           /* reached when the distance to the goal is below this (m) */
  double max_accel;                /* |a| limit (m/s^2) */
  double max_steer_rate;           /* |omega| limit (rad/s) */
  double max_speed;                /* |v| limit (m/s) */
  double max_steer;                /* |phi| end-stop (rad) */
  double control_period;           /* the input is held this long (s) */
  double wheelbase;                /* rear to front axle (m) */
  double body_length, body_width;  /* the robot's body box (m) */
  double body_rear_overhang;       /* the box's rear face behind the rear axle (m) */
  uint32_t obstacle_count;         /* obstacles shown this step */
  uint32_t obstacle_stride;        /* bytes from one obstacle to the next (>= the struct you know) */
  const testbed_obstacle* obstacles;
} testbed_observation;

/* Obstacle i of an observation, whatever the testbed's struct size. */
static inline const testbed_obstacle* testbed_obstacle_at(const testbed_observation* obs, uint32_t i) {
  return (const testbed_obstacle*)((const char*)obs->obstacles + (size_t)i * obs->obstacle_stride);
}

/* Columns a plug-in writes besides (a, omega), declared once at create. Names: 1 to 64
 * lower-case letters, digits and '_', unique; the testbed writes NAME as "plugin.NAME".
 * The strings must stay valid until destroy. */
typedef struct testbed_declaration {
  uint32_t size;                   /* set by the testbed */
  uint32_t step_column_count;      /* per control step: trajectory.csv columns */
  const char* const* step_columns;
  uint32_t run_value_count;        /* per run: metrics.json and a sweep's results.csv */
  const char* const* run_values;
} testbed_declaration;

/* What compute returns. The testbed owns the arrays: step_values is set to NaN before each
 * call (a NaN is written as "nan"); run_values start at 0 and keep what the last call
 * left there, which is the run's value. */
typedef struct testbed_result {
  uint32_t size;          /* set by the testbed */
  double a;               /* commanded acceleration (m/s^2) */
  double omega;           /* commanded steering rate (rad/s) */
  double* step_values;    /* step_column_count of them */
  double* run_values;     /* run_value_count of them */
  char* error;            /* on failure: a NUL-terminated message of at most error_capacity bytes */
  uint32_t error_capacity;
} testbed_result;

/* The entry points. One instance per run; instances of one plug-in may run on different
 * threads at once, so a plug-in keeps its mutable state in its instance, never in globals. */
typedef struct testbed_controller_plugin_api {
  uint32_t size;          /* sizeof(testbed_controller_plugin_api) of the plug-in */
  uint32_t abi_major;     /* TESTBED_PLUGIN_ABI_MAJOR the plug-in was built with */
  uint32_t abi_minor;     /* TESTBED_PLUGIN_ABI_MINOR the plug-in was built with */
  const char* name;       /* for messages */
  /* params_json: the scene's `params` map as JSON text. Returns an instance, or NULL with a
   * NUL-terminated message in error (capacity bytes) for params it rejects. */
  void* (*create)(const char* params_json, testbed_declaration* declaration, char* error,
                  uint32_t error_capacity);
  /* One control step: returns 0, or nonzero with result->error set (the run fails). */
  int (*compute)(void* instance, const testbed_observation* observation, testbed_result* result);
  void (*destroy)(void* instance);
} testbed_controller_plugin_api;

#if defined(__GNUC__)
#define TESTBED_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define TESTBED_PLUGIN_EXPORT
#endif

/* The one symbol a plug-in exports (and defines): its table of entry points, which must
 * live as long as the library is loaded. */
TESTBED_PLUGIN_EXPORT const testbed_controller_plugin_api* testbed_controller_plugin(void);
#define TESTBED_PLUGIN_ENTRY "testbed_controller_plugin"
typedef const testbed_controller_plugin_api* (*testbed_controller_plugin_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* TESTBED_PLUGIN_CONTROLLER_PLUGIN_H_ */
