camera: {fov_y: 0}
objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
