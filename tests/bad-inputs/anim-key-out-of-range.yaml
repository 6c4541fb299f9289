animation: {duration: 2, fps: 30}
materials:
  m: {kd: 0.5, ks: {keys: [[0, 0.2], [1, -0.5]]}}
