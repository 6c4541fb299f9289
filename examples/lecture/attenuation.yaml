# Distance attenuation: the same sphere repeated at growing distance from the light (which
# sits at the left, level with the row). Render it under each mode to compare them:
#   illum render examples/lecture/attenuation.yaml -o none.png --set lights.0.attenuation=none
#   ... linear (1/d), quadratic (1/d², "demasiado forte"), polynomial (the improved model).
camera: {eye: [0, 6, 16], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 35}
ambient: 0.2
background: [0, 0, 0]
lights:
  - {type: point, position: [-9, 2, 5], intensity: 1.0, attenuation: polynomial, kc: 0.25, kl: 0.1, kq: 0.01}
materials:
  matte: {ka: 0.2, kd: 0.8, ks: 0.3, n: 20, color: [0.9, 0.85, 0.7]}
objects:
  - {type: sphere, center: [-6, 0, 0], radius: 1, material: matte}
  - {type: sphere, center: [-3, 0, 0], radius: 1, material: matte}
  - {type: sphere, center: [0, 0, 0], radius: 1, material: matte}
  - {type: sphere, center: [3, 0, 0], radius: 1, material: matte}
  - {type: sphere, center: [6, 0, 0], radius: 1, material: matte}
output: {width: 800, height: 400, encoding: srgb}
