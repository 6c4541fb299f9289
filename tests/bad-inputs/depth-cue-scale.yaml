objects: [{type: sphere, center: [0, 0, 0], radius: 1}]
depth_cue: {front: 1, back: 2, sb: 2}
