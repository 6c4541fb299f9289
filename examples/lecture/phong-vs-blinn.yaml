# Phong's (R·V)^n against the halfway vector's (N·H)^n ("uma aproximação, embora grosseira"):
# the same spheres and light; render once as is (Phong) and once with
# --set model.specular=blinn. For the same n the Blinn highlight is much wider (N·H's angle
# is about half of R·V's), so Blinn needs roughly 4n to look alike.
camera: {eye: [0, 0, 14], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
ambient: 1.0
background: [0, 0, 0]
lights:
  - {type: point, position: [-8, 8, 12], intensity: 1.0}
materials:
  n10: {ka: 0.1, kd: 0.45, ks: 0.5, n: 10}
  n50: {ka: 0.1, kd: 0.45, ks: 0.5, n: 50}
  n200: {ka: 0.1, kd: 0.45, ks: 0.5, n: 200}
objects:
  - {type: sphere, center: [-2.6, 0, 0], radius: 1.1, material: n10}
  - {type: sphere, center: [0, 0, 0], radius: 1.1, material: n50}
  - {type: sphere, center: [2.6, 0, 0], radius: 1.1, material: n200}
model: {specular: phong}
output: {width: 800, height: 320, encoding: linear}
