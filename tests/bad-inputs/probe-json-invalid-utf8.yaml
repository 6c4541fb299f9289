# The lecture's exercise as an `illum eval` probe: the same speed.  illum eval examples/lecture/exercise.yaml --plot exercise.svg
points:
  - {name: A, position: [-4, 0, 0]}
  - {name: P¾, position: [0, 0, 0]}
  - {name: B, position: [1, 0, 0]}
normal: [0, 1, 0]
material: {ka: 0.5, kd: 0.5, ks: 0, n: 1}
ambient: 1
lights:
  - {type: point, position: [-6, 4, 0], intensity: 1}
viewer: {position: [6, 4, 0]}
sweep:
  light: {from: [-6, 4, 0], to: [6, 4, 0]}    # PL0 -> PL1
  viewer: {from: [6, 2, 0], to: [-6, 4, 0]}   # PV0 -> PV1
  samples: 49                                 # t = 0, 1/48, ..., 1
