objects: [{type: box, min: [1, 1, 1], max: [0, 0, 0]}]
