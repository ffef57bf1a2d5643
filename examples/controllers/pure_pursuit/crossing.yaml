# The example plug-in on scenes/regression/crossing-cbf.yaml's crossing, without a safety
# filter: the plug-in's time-to-collision braking lets the obstacle pass. Build the plug-in
# first (README.md): `library` is relative to this file. Loading this scene runs the
# library's code.
name: crossing-pure-pursuit-plugin
description: "No collision: an obstacle crosses the straight line to the goal at 0.5 m/s just when the robot gets there; the pure pursuit plug-in brakes while the time to collision is below ttc_brake, lets it pass, then reaches the goal."
duration: 15
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: crossing
    motion: {type: constant_velocity, start: [3, -1.5], velocity: [0, 0.5]}
controller:
  type: plugin
  library: build/libpure_pursuit.so
  # The plug-in's parameters, here at their defaults (pure_pursuit_plugin.cpp, Params).
  params: {lookahead: 1.0, cruise_speed: 1.0, slow_radius: 1.0, speed_gain: 2.0, steer_gain: 5.0, ttc_brake: 1.5, margin: 0.1}
expect:
  collision: false
  min_clearance_above: 0.05
  admissible: true
  reach_within: 10
  final_error_below: 0.1
