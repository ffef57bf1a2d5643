# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: receding-obstacle-cbf
description: "No collision, filter never active: the receding obstacle of receding-obstacle-none moves away behind the robot; the cbf safety filter only holds the input bounds and speed limit, and the goal is reached."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: receding
    motion: {type: constant_velocity, start: [-1.5, 0], velocity: [-0.5, 0]}
controller:
  type: sdre
  cost: none
  safety_filter: {type: cbf}
expect:
  collision: false
  filter_slack: false
  admissible: true
  final_error_below: 0.1
