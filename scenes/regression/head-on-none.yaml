# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: head-on-none
description: "Collision: an obstacle drives head-on along the robot's straight line to the goal; the 'none' cost ignores it."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: oncoming
    motion: {type: constant_velocity, start: [8, 0], velocity: [-0.5, 0]}
controller:
  type: sdre
  cost: none
expect:
  collision: true
