animation: {duration: 2, fps: 10}
lights:
  - {type: point, position: {keys: [[0, [0, 5]], [1, [1, 5]]]}}
