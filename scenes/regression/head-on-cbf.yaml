# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: head-on-cbf
description: "No collision: the obstacle of head-on-none drives at 0.5 m/s along the robot's line towards it; with the cbf safety filter the robot brakes, then backs away at the obstacle's speed, never touching it."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: oncoming
    motion: {type: constant_velocity, start: [8, 0], velocity: [-0.5, 0]}
controller:
  type: sdre
  cost: none
  safety_filter: {type: cbf}
expect:
  collision: false
  filter_slack: false
  admissible: true
