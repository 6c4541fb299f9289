lights: [{position: [0, 5, 0], intensity: .nan}]
objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
