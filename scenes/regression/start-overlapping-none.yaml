# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: start-overlapping-none
description: "Collision: the robot starts with its body overlapping a fixed obstacle (contact at t = 0)."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: -4, y: 0}
obstacles:
  - name: overlapping
    motion: {type: fixed, start: [0.3, 0.1]}
controller:
  type: sdre
  cost: none
expect:
  collision: true
