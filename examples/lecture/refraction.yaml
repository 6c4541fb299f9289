# Refraction, "para modelar objectos transparentes": Snell's law ηi·sin θi = ηr·sin θr.
# A glass sphere and a glass block (η = 1.5) over a checkered floor: through the sphere the
# floor is seen bent and upside down; the block shifts the rows behind it, and at the grazing
# angles of its far faces the light inside is totally internally reflected (the bright rims).
# Their shadows are light: shadow rays pass the glass, weakened by kt at each surface.
camera: {eye: [0, 3.2, 9], look_at: [0, 0.6, 0], up: [0, 1, 0], fov_y: 40}
ambient: 0.3
background: [0.25, 0.3, 0.4]
ior: 1.0                                   # the outside medium: air
lights:
  - {type: point, position: [-4, 8, 6], intensity: 0.9}
materials:
  glass: {ka: 0, kd: 0, ks: 0.6, n: 200, kr: 0.1, kt: 0.9, ior: 1.5}
  dark: {ka: 0.5, kd: 0.6, color: [0.15, 0.15, 0.2]}
  light: {ka: 0.5, kd: 0.6, color: [0.9, 0.85, 0.75]}
objects:
  - {type: sphere, center: [-1.5, 1, 0], radius: 1, material: glass}
  - {type: box, min: [0.6, 0.02, -0.8], max: [2.8, 1.6, 0.6], material: glass, transform: [{rotate: [0, 1, 0, -25]}]}
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: light}
  # The floor's checks: dark tiles as thin boxes just above the light floor.
  - {type: box, min: [-6, 0, -6], max: [-4, 0.01, -4], material: dark}
  - {type: box, min: [-2, 0, -6], max: [0, 0.01, -4], material: dark}
  - {type: box, min: [2, 0, -6], max: [4, 0.01, -4], material: dark}
  - {type: box, min: [-4, 0, -4], max: [-2, 0.01, -2], material: dark}
  - {type: box, min: [0, 0, -4], max: [2, 0.01, -2], material: dark}
  - {type: box, min: [4, 0, -4], max: [6, 0.01, -2], material: dark}
  - {type: box, min: [-6, 0, -2], max: [-4, 0.01, 0], material: dark}
  - {type: box, min: [-2, 0, -2], max: [0, 0.01, 0], material: dark}
  - {type: box, min: [2, 0, -2], max: [4, 0.01, 0], material: dark}
  - {type: box, min: [-4, 0, 0], max: [-2, 0.01, 2], material: dark}
  - {type: box, min: [0, 0, 0], max: [2, 0.01, 2], material: dark}
  - {type: box, min: [4, 0, 0], max: [6, 0.01, 2], material: dark}
  - {type: box, min: [-6, 0, 2], max: [-4, 0.01, 4], material: dark}
  - {type: box, min: [-2, 0, 2], max: [0, 0.01, 4], material: dark}
  - {type: box, min: [2, 0, 2], max: [4, 0.01, 4], material: dark}
model: {max_depth: 6, shadows: true}   # shadows through glass: kt·Tc at each surface
output: {width: 800, height: 450, encoding: srgb}
