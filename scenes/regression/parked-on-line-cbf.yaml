# Regression scene: the outcome is physically obvious and asserted by `testbed check`.
name: parked-on-line-cbf
description: "No collision: the same parked obstacle on the straight line to the goal as parked-on-line-none, but the nominal law's input passes the cbf safety filter, which brakes (head-on, steering cannot open the gap at first order) and keeps the robot short of it; the goal behind it is not reached."
duration: 12
start: {x: 0, y: 0, theta: 0, v: 0, phi: 0}
goal: {x: 6, y: 0}
obstacles:
  - name: parked
    motion: {type: fixed, start: [3, 0]}
controller:
  type: sdre
  cost: none
  safety_filter: {type: cbf}
expect:
  collision: false
  min_clearance_above: 0.2
  filter_slack: false
  admissible: true
