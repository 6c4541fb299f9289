animation: {duration: 2}
objects:
  - {type: mesh, file: {keys: [[0, a.obj], [1, b.obj]], interpolation: step}}
