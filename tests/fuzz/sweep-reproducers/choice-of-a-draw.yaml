name: r
scene: x.yaml
samples: 2
random:
  goal.x: {choice: [{uniform: [0, 1]}, 2]}
  obstacles: {repeat: {count: {choice: [0, 2]}, item: {motion: {type: fixed, start: [{uniform: [5, 6]}, 0]}}}}
