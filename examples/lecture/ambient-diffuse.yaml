# "Componente ambiente + difusa": I = ka·Ia + kd·Ip·cos θ. The faces differ, and the face the
# light does not reach keeps the ambient level instead of going black.
camera: {eye: [5, 4, 6], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
ambient: 0.3
background: [0.15, 0.15, 0.2]
lights:
  - {type: point, position: [-2, 8, 5], intensity: 1.0}
materials:
  grey: {ka: 0.6, kd: 0.6, color: [1, 1, 1]}
objects:
  - {type: box, min: [-1, -1, -1], max: [1, 1, 1], material: grey}
model: {terms: [ambient, diffuse]}
output: {width: 640, height: 480, encoding: srgb}
