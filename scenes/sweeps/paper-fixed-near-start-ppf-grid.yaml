# Study 1 of the sweep issue, scenario fixed-near-start: the paper's ppf cost over what the paper
# leaves open (the cost's w, s and r_ob across orders of magnitude, the regularisation
# epsilon, the obstacle's radius, the SDC split alpha). Is there any setting for which the
# paper's claim holds (no collision, goal reached, admissible inputs)? summary.json's
# methods[0].grid gives the fraction of grid points that meet it and the best ones.
# Figures and summary: docs/studies/paper-grid/fixed-near-start/ (the README gives the command).
name: paper-fixed-near-start-ppf-grid
description: "The ppf cost on the paper's fixed-near-start scenario over w, s, r_ob, epsilon, obstacle radius and alpha."
scene: ../paper/fixed-near-start-ppf.yaml
keep: none
methods:
  ppf: {}  # the base scene's own controller: one method, named for the summary
set:
  output.plots: false
  output.trajectory: false
grid:
  controller.apf.w: {logspace: [0.001, 1000, 7]}
  controller.apf.s: {logspace: [0.001, 1000, 7]}
  controller.apf.r_ob: [0.1, 0.3, 1, 3]
  controller.epsilon: [0.0001, 0.001, 0.01]
  obstacles[0].shape.radius: [0.1, 0.25]
  controller.alpha: [[0.3, 0.7, 0.5], [0.1, 0.9, 0.5], [0.7, 0.3, 0.5]]
