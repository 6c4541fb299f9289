objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
model: {shading: smooth}
