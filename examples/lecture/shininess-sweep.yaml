# The specular exponent n swept from 1 to 200 on one sphere (ks = 0.5): the highlight shrinks
# and sharpens as n grows, as along a row of the lecture's grid. n is keyed on a roughly
# geometric scale (1, 3, 10, 30, 100, 200), smooth in between, so each second shows a step
# the eye can follow.
#   illum render examples/lecture/shininess-sweep.yaml -o sweep.webp
animation: {duration: 5, fps: 24}
camera: {eye: [0, 0, 8], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
ambient: 1.0
lights:
  - {type: point, position: [-10, 10, 15], intensity: 1.0}
materials:
  shiny:
    ka: 0.1
    kd: 0.45
    ks: 0.5
    n: {keys: [[0, 1], [1, 3], [2, 10], [3, 30], [4, 100], [5, 200]], interpolation: smooth}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1.5, material: shiny}
output: {width: 480, height: 360, samples: 4}
