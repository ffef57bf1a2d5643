# The 10 s, five-obstacle scene of the per-step benchmarks (bench/five_obstacle_scene.h),
# for python_bench.py, which sets its controller.
name: five-obstacle-bench
duration: 10
start: {x: -4, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 4, y: 0.5}
obstacles:
  - motion: {type: fixed, start: [-1, 0.3]}
  - motion: {type: constant_velocity, start: [1, -2], velocity: [0, 0.4]}
  - motion: {type: constant_acceleration, start: [3, 2], velocity: [0, -0.2], acceleration: [0, -0.05]}
  - motion: {type: circular, start: [0, 1.5], centre: [0, 1], angular_rate: 0.5}
  - shape: {type: box, size: [0.6, 0.4, 1]}
    motion: {type: waypoints, start: [2, -1], waypoints: [[2, 1.5], [-2, 1.5]], speed: 0.3}
