points: [[0, .nan, 0]]
normal: [0, 1, 0]
lights: [{position: [0, 5, 0]}]
viewer: {position: [0, 5, 5]}
