camera: {eye: [1, 2, 3], look_at: [1, 2, 3]}
objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
