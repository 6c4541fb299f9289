objects: [{type: box, min: [0, 0, 0], max: [1, 1, 1], transform: [{scale: 0}]}]
