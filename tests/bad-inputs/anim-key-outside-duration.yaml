animation: {duration: 2, fps: 10}
camera: {eye: {keys: [[0, [0, 0, 20]], [3, [0, 0, 10]]]}}
