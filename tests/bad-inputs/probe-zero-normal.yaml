points: [[0, 0, 0]]
normal: [0, 0, 0]
lights: [{position: [0, 5, 0]}]
viewer: {position: [0, 5, 5]}
