# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: crossing-cbf
description: "No collision: an obstacle crosses the straight line to the goal at 0.5 m/s just when the robot gets there; the cbf safety filter changes the nominal input to let it pass, and the goal is reached."
duration: 15
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: crossing
    motion: {type: constant_velocity, start: [3, -1.5], velocity: [0, 0.5]}
controller:
  type: sdre
  cost: none
  safety_filter: {type: cbf}
expect:
  collision: false
  filter_slack: false
  admissible: true
  final_error_below: 0.1
