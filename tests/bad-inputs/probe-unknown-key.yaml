points: [[0, 0, 0]]
normal: [0, 1, 0]
lights: [{position: [0, 5, 0]}]
viewr: {position: [0, 5, 5]}
