# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: offset-obstacle-none
description: "No collision: the same straight run as parked-on-line-none with the obstacle 1.5 m off the line; the robot reaches the goal."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: aside
    motion: {type: fixed, start: [3, 1.5]}
controller:
  type: sdre
  cost: none
expect:
  collision: false
  min_clearance_above: 0.5
  final_error_below: 0.1
