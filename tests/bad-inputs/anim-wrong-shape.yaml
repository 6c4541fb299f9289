animation: {duration: 2, fps: 10}
ambient: {keys: [[0, 1], [1, [1, 0.5, 0.5]]]}
