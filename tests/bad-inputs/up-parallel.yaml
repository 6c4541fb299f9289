camera: {eye: [0, 10, 0], look_at: [0, 0, 0], up: [0, 1, 0]}
objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
