# The sweep examples/python/compare.py runs: ppf and ppf with the cbf safety filter on 200
# of the random multi-obstacle scenarios of scenes/sweeps/random-methods.yaml (the same
# seed and distributions, so its first 200 samples), kinematic plant; compare.py adds its
# Python controller as a third method.
name: python-compare
description: "A Python controller beside ppf and ppf-cbf on 200 random multi-obstacle scenarios, kinematic plant."
scene: ../../scenes/sweeps/bases/random.yaml
seed: 20261217
keep: none
methods:
  ppf: {controller.cost: ppf}
  ppf-cbf: {controller.cost: ppf, controller.safety_filter: {type: cbf}}
samples: 200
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
