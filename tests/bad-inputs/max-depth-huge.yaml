objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
model: {max_depth: 1000}
