# The control experiment of the sensing studies (issue 18, docs/sensing.md): the five
# methods of random-methods.yaml on its 1,000 random scenarios (the same seed and draws,
# kinematic plant) with no obstacle ever shown to the controller (a sensing range of
# 1e-9 m). What a method achieves here it achieves without avoiding anything.
# Figures and summary: docs/studies/random-blind/ (the README gives the command).
name: random-blind
description: "Five methods on 1,000 random scenarios, no obstacle ever shown to the controller."
scene: bases/random.yaml
seed: 20261217
keep: none
set:
  sensing.obstacles.range: 1e-9
methods:
  lqr: {controller: {type: lqr, Q: [50, 50, 1, 1, 30], R: [5, 5]}}
  ppf: {controller.cost: ppf}
  mohammadi2016: {controller.cost: mohammadi2016}
  rostami2018: {controller.cost: rostami2018}
  ppf-cbf: {controller.cost: ppf, controller.safety_filter: {type: cbf}}
samples: 1000
random:
  goal.x: {uniform: [4, 8]}
  goal.y: {uniform: [-3, 3]}
  obstacles:
    repeat:
      count: {integer: [1, 5]}
      item:
        shape: {type: cylinder, radius: {uniform: [0.15, 0.4]}, height: 1}
        motion:
          choice:
            fixed:
              type: fixed
              start: [{uniform: [0.5, 8]}, {uniform: [-3.5, 3.5]}]
            constant_velocity:
              type: constant_velocity
              start: [{uniform: [0.5, 8]}, {uniform: [-3.5, 3.5]}]
              velocity: [{normal: {mean: 0, std: 0.3, clip: [-1, 1]}}, {normal: {mean: 0, std: 0.3, clip: [-1, 1]}}]
            constant_acceleration:
              type: constant_acceleration
              start: [{uniform: [0.5, 8]}, {uniform: [-3.5, 3.5]}]
              velocity: [{normal: {mean: 0, std: 0.2, clip: [-0.6, 0.6]}}, {normal: {mean: 0, std: 0.2, clip: [-0.6, 0.6]}}]
              acceleration: [{uniform: [-0.1, 0.1]}, {uniform: [-0.1, 0.1]}]
            circular:
              type: circular
              start: [{uniform: [0.5, 8]}, {uniform: [-3.5, 3.5]}]
              centre: [{uniform: [2, 6]}, {uniform: [-2, 2]}]
              angular_rate: {uniform: [-0.3, 0.3]}
reject:
  min_start_goal_distance: 4
  obstacle_start_clearance: 0.5
  obstacle_goal_clearance: 0.5
