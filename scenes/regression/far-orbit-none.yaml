# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: far-orbit-none
description: "No collision: an obstacle circles (centre (3, 4), radius 1 m) far from the straight run to the goal."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: orbiter
    motion: {type: circular, start: [4, 4], centre: [3, 4], angular_rate: 1.5}
controller:
  type: sdre
  cost: none
expect:
  collision: false
  min_clearance_above: 1.0
  final_error_below: 0.1
