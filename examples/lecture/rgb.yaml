# Colour in lights and objects, the book's form:
#   Iλ = ka·Iaλ·Odλ + f_att·Ipλ·[kd·Odλ·(N·L) + ks·Osλ·(R·V)^n], λ ∈ {R, G, B}.
# A warm key light and a cool fill light; diffuse colours Od, and specular colours Os that are
# white (plastic-like), the object's own colour (metal-like) or a contrasting one.
camera: {eye: [0, 2, 12], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 35}
ambient: [0.2, 0.2, 0.25]
background: [0.05, 0.05, 0.08]
lights:
  - {type: point, position: [-6, 6, 8], intensity: [1.0, 0.9, 0.7]}
  - {type: point, position: [7, 2, 6], intensity: [0.2, 0.3, 0.6]}
materials:
  red-plastic: {ka: 0.3, kd: 0.7, ks: 0.6, n: 40, color: [0.9, 0.1, 0.1], specular_color: [1, 1, 1]}
  gold-metal: {ka: 0.3, kd: 0.5, ks: 0.8, n: 25, color: [0.9, 0.7, 0.2], specular_color: [0.9, 0.7, 0.2]}
  teal-odd: {ka: 0.3, kd: 0.7, ks: 0.7, n: 60, color: [0.1, 0.6, 0.6], specular_color: [1, 0.3, 0.8]}
  floor: {ka: 0.4, kd: 0.6, color: [0.5, 0.5, 0.55]}
objects:
  - {type: sphere, center: [-2.5, 0, 0], radius: 1, material: red-plastic}
  - {type: sphere, center: [0, 0, 0], radius: 1, material: gold-metal}
  - {type: sphere, center: [2.5, 0, 0], radius: 1, material: teal-odd}
  - {type: plane, point: [0, -1, 0], normal: [0, 1, 0], material: floor}
model: {shadows: true}
output: {width: 800, height: 450, encoding: srgb}
