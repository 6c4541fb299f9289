lights: [{type: spot, position: [0, 5, 0], direction: [0, -1, 0]}]
objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
