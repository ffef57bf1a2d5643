# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: timed-walker-stops-on-line-none
description: "Collision: a recorded walker (waypoints_timed) steps onto the straight line to the goal at t = 0.3 s and stays there; the 'none' cost has no obstacle term, so the robot, which reaches x = 2 only at t = 0.6 s, drives into it."
duration: 8
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: walker
    motion: {type: waypoints_timed, waypoints: [[0, 3, 0.8], [0.3, 3, 0]]}
controller:
  type: sdre
  cost: none
expect:
  collision: true
