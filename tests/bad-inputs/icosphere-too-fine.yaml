objects: [{type: icosphere, subdivisions: 12}]
