# The base scene of the random-scenario studies (../random-methods*.yaml): the robot at rest at
# the origin facing +x; the sweeps draw the goal and 1-5 moving obstacles. Not a study by
# itself: `testbed run` on it drives to (6, 0) with no obstacle.
name: random-base
description: "Base of the random-scenario sweeps: start at the origin, goal and obstacles drawn by the sweep."
duration: 15
dt: 0.001
control_period: 0.01
plant: kinematic
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0, tolerance: 0.1}
controller:
  type: sdre
  cost: ppf
  Q: [50, 50, 1, 1, 30]
  R: [5, 5]
output:
  plots: false
