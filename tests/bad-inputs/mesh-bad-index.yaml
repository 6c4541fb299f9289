objects: [{type: mesh, vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], indices: [[0, 1, 7]]}]
