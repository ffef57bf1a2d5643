# §4.1, Table 2 of Asgari & Nokhbe Foghahayee (2020), method ppf.
# Reported, not asserted: docs/paper.md's "The paper's scenarios on this testbed" sets the testbed's numbers beside the paper's.
name: constant-velocity-ppf
description: "Paper §4.1, Table 2: ppf on the constant-velocity scenario. Paper values; choices the paper leaves open (robot size, alpha, w/s/r_ob, theta0=0) are the spec's defaults."
duration: 10
dt: 0.001
control_period: 0.01
plant: kinematic
start: {x: -3, y: 3, theta: 0, v: 0, phi: 0}
goal: {x: 3, y: 1, tolerance: 0.1}
obstacles:
  - name: obstacle
    shape: {type: cylinder, radius: 0.25, height: 1.0}
    motion:
      type: constant_velocity
      start: [0, 2]
      velocity: [-0.2, -0.2]
controller:
  type: sdre
  cost: ppf
  Q: [50, 50, 1, 1, 30]
  R: [5, 5]
