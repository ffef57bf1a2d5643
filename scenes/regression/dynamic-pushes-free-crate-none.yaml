# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: dynamic-pushes-free-crate-none
description: "A free 2 kg crate (mass given) on the straight line to the goal, on the Bullet plant: the 'none' cost drives the 20 kg robot into it and the robot shoves it ahead and still reaches the goal. The same crate without a mass is immovable and stops the robot (see dynamic-parked-on-line-none)."
duration: 6
plant: dynamic
stop_on_collision: false
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 4, y: 0}
obstacles:
  - name: crate
    shape: {type: box, size: [0.4, 0.4, 0.4]}
    motion: {type: fixed, start: [2, 0]}
    mass: 2
controller:
  type: sdre
  cost: none
expect:
  collision: true
  reach_within: 4.0
