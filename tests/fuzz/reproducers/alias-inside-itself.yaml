name: t
start: {x: 0, y: 0}
goal: {x: 1, y: 1}
obstacles: &o
  - motion: *o
