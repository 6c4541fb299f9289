animation: {duration: 2, fps: 10}
lights:
  - {type: point, position: {keys: [[1, [0, 5, 0]], [0.5, [1, 5, 1]]]}}
