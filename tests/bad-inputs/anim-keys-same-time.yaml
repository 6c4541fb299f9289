animation: {duration: 2, fps: 10}
materials:
  m: {kd: 0.5, ks: {keys: [[0, 0.1], [0, 0.5]]}}
