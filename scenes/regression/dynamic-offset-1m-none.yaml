# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: dynamic-offset-1m-none
description: "No collision on the Bullet plant: the run of dynamic-parked-on-line-none with the obstacle 1 m off the line (the body's half width plus the obstacle's radius is 0.475 m); the robot passes it and reaches the goal."
duration: 8
plant: dynamic
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: aside
    motion: {type: fixed, start: [3, 1.0]}
controller:
  type: sdre
  cost: none
expect:
  collision: false
  min_clearance_above: 0.3
  final_error_below: 0.1
