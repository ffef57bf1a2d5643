# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: crossing-cbf-noisy
description: "No collision: crossing-cbf with imperfect sensing well inside the filter's margins (noise 2 cm on the obstacle's centre and 2 cm/s on its velocity, a fifth of the measurements lost and extrapolated, 50 ms latency, a 20 ms input delay, a noisy disturbance); the filter still lets the obstacle pass and the goal is reached. Not asserted: admissibility (the disturbance carries v 0.002 m/s past max_speed)."
duration: 15
seed: 1
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: crossing
    motion: {type: constant_velocity, start: [3, -1.5], velocity: [0, 0.5]}
controller:
  type: sdre
  cost: none
  safety_filter: {type: cbf}
sensing:
  obstacles: {position_std: 0.02, velocity_std: 0.02, dropout: 0.2, on_dropout: extrapolate, latency: 0.05}
  actuation: {input_delay: 0.02, disturbance: {accel_std: 0.2, yaw_rate_std: 0.02}}
expect:
  collision: false
  final_error_below: 0.1
