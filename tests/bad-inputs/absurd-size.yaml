objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
output: {width: 100000, height: 100000}
