# The sweep whose results seed the results.csv fuzz target (tests/fuzz/results_summary_fuzz.cpp,
# seeds written by results_seeds.cpp): three methods, one with the safety filter, a group
# key, two grid keys of which one combination is invalid (3 ms is no whole number of 2 ms
# steps: those runs are error rows), random samples. Every kind of cell and outcome.
name: fuzz-results
scene: ../../scenes/paper/constant-velocity-ppf.yaml
seed: 3
keep: none
set:
  duration: 2
  output.trajectory: false
  output.plots: false
methods:
  lqr: {controller: {type: lqr, Q: [50, 50, 1, 1, 30], R: [5, 5]}}
  ppf: {controller.cost: ppf}
  ppf-cbf: {controller.cost: ppf, controller.safety_filter: {type: cbf}}
groups:
  sensing.obstacles.position_std: [0, 0.1]
grid:
  dt: [0.001, 0.002]
  control_period: [0.01, 0.003]
samples: 2
random:
  goal.x: {uniform: [1, 4]}
