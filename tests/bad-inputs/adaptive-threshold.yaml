objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
output: {adaptive: true, adaptive_threshold: 300}
