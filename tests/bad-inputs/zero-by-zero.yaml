objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
output: {width: 0, height: 0}
