# §4.3, Table 4 of Asgari & Nokhbe Foghahayee (2020), method ppf.
# Reported, not asserted: docs/paper.md's "The paper's scenarios on this testbed" sets the testbed's numbers beside the paper's.
name: circular-ppf
description: "Paper §4.3, Table 4: ppf on the circular scenario. Paper values; choices the paper leaves open (robot size, alpha, w/s/r_ob, theta0=0) are the spec's defaults. The paper gives neither centre nor radius: this scene circles centre (-3, 1.5) with radius 0.5 m (start (-3, 2) is the top of the circle), at a constant 2 rad/s."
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
      type: circular
      start: [-3, 2]
      centre: [-3, 1.5]
      angular_rate: 2.0
      angular_acceleration: 0.0
controller:
  type: sdre
  cost: ppf
  Q: [50, 50, 1, 1, 20]
  R: [10, 5]
