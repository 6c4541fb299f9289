camera: {eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
objects: [{type: sphere, center: [0, 0, 0], radius: .nan}]
