# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: receding-obstacle-none
description: "No collision: an obstacle starts behind the robot and moves away from it while the robot drives the other way."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: receding
    motion: {type: constant_velocity, start: [-1.5, 0], velocity: [-0.5, 0]}
controller:
  type: sdre
  cost: none
expect:
  collision: false
  final_error_below: 0.1
