# The point-robot variant of paper-fixed-near-start-ppf-grid.yaml (docs/studies.md, study 1): the same
# grid over what the paper leaves open (w, s, r_ob, epsilon, alpha), with a 5 × 5 cm body
# centred on the rear axle and an obstacle 5 cm across (radius 0.025 m), sizes the paper
# does not give. Two methods on each grid point: ppf as the paper states it, and ppf shown
# no obstacle at all (a sensing range of 1e-9 m: the none law). Where both miss the
# obstacle, the miss is the geometry's, not the cost's.
# Figures and summary: docs/studies/paper-grid-point/fixed-near-start/ (the README gives the command).
name: paper-fixed-near-start-ppf-point-grid
description: "The ppf cost on the paper's fixed-near-start scenario as a point robot (5 cm body, 5 cm obstacle), seeing and blind."
scene: ../paper/fixed-near-start-ppf.yaml
keep: none
methods:
  ppf: {}
  ppf-blind: {sensing.obstacles.range: 1e-9}
set:
  output.plots: false
  output.trajectory: false
  robot.body: {length: 0.05, width: 0.05, height: 0.2, rear_overhang: 0.025}
  robot.wheel_radius: 0.02
  robot.wheel_width: 0.02
  obstacles[0].shape.radius: 0.025
grid:
  controller.apf.w: {logspace: [0.001, 1000, 7]}
  controller.apf.s: {logspace: [0.001, 1000, 7]}
  controller.apf.r_ob: [0.1, 0.3, 1, 3]
  controller.epsilon: [0.0001, 0.001, 0.01]
  controller.alpha: [[0.3, 0.7, 0.5], [0.1, 0.9, 0.5], [0.7, 0.3, 0.5]]
