# Appendix 1 case 4 of Asgari & Nokhbe Foghahayee (2020), method rostami2018.
# Reported, not asserted: docs/paper.md's "The paper's scenarios on this testbed" sets the testbed's numbers beside the paper's.
name: fixed-near-start-rostami2018
description: "Paper Appendix 1 case 4: rostami2018 on the fixed-near-start scenario. Paper values; choices the paper leaves open (robot size, alpha, w/s/r_ob, theta0=0) are the spec's defaults."
duration: 15
dt: 0.001
control_period: 0.01
plant: kinematic
start: {x: -2, y: -2, theta: 0, v: 0, phi: 0}
goal: {x: 5, y: 5, tolerance: 0.1}
obstacles:
  - name: obstacle
    shape: {type: cylinder, radius: 0.25, height: 1.0}
    motion:
      type: fixed
      start: [-1.5, -1.5]
controller:
  type: sdre
  cost: rostami2018
  Q: [50, 50, 1, 1, 30]
  R: [5, 5]
