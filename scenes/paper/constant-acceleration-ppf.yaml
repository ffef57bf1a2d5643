# §4.2, Table 3 of Asgari & Nokhbe Foghahayee (2020), method ppf.
# Reported, not asserted: docs/paper.md's "The paper's scenarios on this testbed" sets the testbed's numbers beside the paper's.
name: constant-acceleration-ppf
description: "Paper §4.2, Table 3: ppf on the constant-acceleration scenario. Paper values; choices the paper leaves open (robot size, alpha, w/s/r_ob, theta0=0) are the spec's defaults."
duration: 10
dt: 0.001
control_period: 0.01
plant: kinematic
start: {x: 2, y: 2, theta: 0, v: 0, phi: 0}
goal: {x: -4, y: 1, tolerance: 0.1}
obstacles:
  - name: obstacle
    shape: {type: cylinder, radius: 0.25, height: 1.0}
    motion:
      type: constant_acceleration
      start: [-1, 1]
      velocity: [0.1, 0.1]
      acceleration: [0.3, -0.2]
controller:
  type: sdre
  cost: ppf
  Q: [50, 50, 1, 1, 1]
  R: [20, 5]
