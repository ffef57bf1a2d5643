# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: timed-walker-crosses-behind-none
description: "No collision: a recorded walker (waypoints_timed) waits 2 m beside the line until t = 0.5 s, then crosses it at x = 1 at t = 1 s, when the robot, past x = 2 from t = 0.6 s, is well beyond; the body's rear face then stays more than 1 m from it."
duration: 8
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: walker
    motion: {type: waypoints_timed, waypoints: [[0.5, 1, 2], [1.5, 1, -2]]}
controller:
  type: sdre
  cost: none
expect:
  collision: false
  min_clearance_above: 1.0
  final_error_below: 0.1
