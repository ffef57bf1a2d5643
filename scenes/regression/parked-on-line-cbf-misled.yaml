# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: parked-on-line-cbf-misled
description: "Collision: parked-on-line-cbf, but every measurement of the obstacle is 3 m to the side (a bias), so the filter sees nothing ahead and lets the nominal law drive into the real obstacle; collisions are judged on the truth, not on what the controller was shown."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: parked
    motion: {type: fixed, start: [3, 0]}
controller:
  type: sdre
  cost: none
  safety_filter: {type: cbf}
sensing:
  obstacles: {position_bias: [0, 3]}
expect:
  collision: true
