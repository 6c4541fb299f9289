materials:
  m: {kd: 0.5, n: {keys: [[0, 1], [2, 200]]}}
