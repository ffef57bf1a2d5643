# The example plug-in beside the paper's method, with and without the CBF safety filter,
# on the shipped 1,000 random scenarios of scenes/sweeps/random-methods.yaml (the same seed
# and draws, so the same scenarios): build the plug-in first (README.md), then
#   testbed sweep run methods.yaml -j 2 --out out/pure-pursuit-methods
# `library` is relative to this file. Loading this sweep runs the library's code.
name: pure-pursuit-methods
description: "The pure pursuit plug-in beside ppf and ppf-cbf on the 1,000 random multi-obstacle scenarios of random-methods, kinematic plant."
scene: ../../../scenes/sweeps/bases/random.yaml
seed: 20261217
keep: none
methods:
  ppf: {controller.cost: ppf}
  ppf-cbf: {controller.cost: ppf, controller.safety_filter: {type: cbf}}
  pure-pursuit: {controller: {type: plugin, library: build/libpure_pursuit.so}}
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
