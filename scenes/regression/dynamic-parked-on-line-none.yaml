# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: dynamic-parked-on-line-none
description: "Collision on the Bullet plant: a fixed obstacle parked on the straight line to the goal; the 'none' cost has no obstacle term, so the four-wheeled robot drives straight into it."
duration: 6
plant: dynamic
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: parked
    motion: {type: fixed, start: [3, 0]}
controller:
  type: sdre
  cost: none
expect:
  collision: true
