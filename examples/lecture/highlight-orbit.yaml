# A point light orbiting a Phong sphere (ka = 0.1, kd = 0.45, ks = 0.5, n = 27, as the grid's
# highlight sphere): the highlight moves round the sphere, always halfway between L and V (R
# points at the eye there). One turn in 4 s, as a loop; the light's path is keyed every 22.5°
# with smooth interpolation.
#   illum render examples/lecture/highlight-orbit.yaml -o orbit.webp
animation: {duration: 4, fps: 24, loop: true}
camera: {eye: [0, 0, 8], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
ambient: 1.0
lights:
  - type: point
    intensity: 1.0
    position: {interpolation: smooth,
               keys: [[0, [7, 0, 6]],
                   [0.25, [6.4672, 2.6788, 6]],
                   [0.5, [4.9497, 4.9497, 6]],
                   [0.75, [2.6788, 6.4672, 6]],
                   [1, [0, 7, 6]],
                   [1.25, [-2.6788, 6.4672, 6]],
                   [1.5, [-4.9497, 4.9497, 6]],
                   [1.75, [-6.4672, 2.6788, 6]],
                   [2, [-7, 0, 6]],
                   [2.25, [-6.4672, -2.6788, 6]],
                   [2.5, [-4.9497, -4.9497, 6]],
                   [2.75, [-2.6788, -6.4672, 6]],
                   [3, [-0, -7, 6]],
                   [3.25, [2.6788, -6.4672, 6]],
                   [3.5, [4.9497, -4.9497, 6]],
                   [3.75, [6.4672, -2.6788, 6]],
                   [4, [7, -0, 6]]]}
materials:
  shiny: {ka: 0.1, kd: 0.45, ks: 0.5, n: 27, color: [0.85, 0.35, 0.2]}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1.5, material: shiny}
output: {width: 480, height: 360, samples: 4}
