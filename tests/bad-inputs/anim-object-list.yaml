animation: {duration: 2}
objects: {keys: [[0, []], [1, []]], interpolation: step}
