materials: {shiny: {ks: 0.5}}
objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: shinny}]
