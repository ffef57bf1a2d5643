# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: rammed-at-goal-none
description: "Collision: the robot starts on its goal and stays there; an obstacle moving at constant velocity runs straight into it."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 0, y: 0}
obstacles:
  - name: rammer
    motion: {type: constant_velocity, start: [0.25, 4], velocity: [0, -1]}
controller:
  type: sdre
  cost: none
expect:
  collision: true
