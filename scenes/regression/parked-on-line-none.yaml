# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: parked-on-line-none
description: "Collision: a fixed obstacle parked on the straight line to the goal; the 'none' cost has no obstacle term and, from theta=0 with the goal straight ahead, the x and y chains of the SDC pair decouple, so the robot drives straight through it."
duration: 12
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
