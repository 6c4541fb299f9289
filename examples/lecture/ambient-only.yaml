# "Se considerássemos apenas esta componente [ambiente] ... todas as faces teriam a mesma
# intensidade luminosa ... As arestas não se distinguem."  I = ka·Ia: every face of the cube
# has the same intensity, whatever the light, and the edges vanish.
camera: {eye: [5, 4, 6], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
ambient: 1.0
background: [0.15, 0.15, 0.2]
lights:
  - {type: point, position: [-2, 8, 5], intensity: 1.0}
materials:
  grey: {ka: 0.6, kd: 0.6, color: [1, 1, 1]}
objects:
  - {type: box, min: [-1, -1, -1], max: [1, 1, 1], material: grey}
model: {terms: [ambient]}
output: {width: 640, height: 480, encoding: srgb}
