# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: rammed-from-behind-cbf
description: "Unavoidable collision, reported by the slack: an obstacle comes from behind along the robot's line at 2 m/s while robot.max_speed is 1 m/s (saturation on); no admissible input keeps the barrier, so the cbf safety filter relaxes its row (filter_slack) and the obstacle hits."
duration: 6
start: {x: 0, y: 0, theta: 0, v: 1, phi: 0}
goal: {x: 20, y: 0}
robot: {max_speed: 1.0, saturate_inputs: true}
obstacles:
  - name: chaser
    motion: {type: constant_velocity, start: [-3, 0], velocity: [2, 0]}
controller:
  type: sdre
  cost: none
  safety_filter: {type: cbf}
expect:
  collision: true
  filter_slack: true
  admissible: true
