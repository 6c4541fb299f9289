# Atmospheric attenuation (depth cueing), "com Z decrescente com a distância ao observador":
#   I'λ = s0·Iλ + (1 − s0)·Idcλ,  s0 = sb + (z0 − zb)(sf − sb)/(zf − zb),
# with sf = 1 in front of `front` (10 units from the eye) and sb = 0 beyond `back` (40 units).
# A row of spheres recedes into the atmosphere's colour Idc; rays that hit nothing get Idc.
camera: {eye: [6, 2, 8], look_at: [0, 0, -12], up: [0, 1, 0], fov_y: 45}
ambient: 1.0
background: [0, 0, 0]
lights:
  - {type: directional, direction: [-1, -1, -0.5], intensity: 0.9}
materials:
  orange: {ka: 0.15, kd: 0.7, ks: 0.4, n: 30, color: [1.0, 0.45, 0.1]}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: orange}
  - {type: sphere, center: [0, 0, -6], radius: 1, material: orange}
  - {type: sphere, center: [0, 0, -12], radius: 1, material: orange}
  - {type: sphere, center: [0, 0, -18], radius: 1, material: orange}
  - {type: sphere, center: [0, 0, -24], radius: 1, material: orange}
  - {type: sphere, center: [0, 0, -30], radius: 1, material: orange}
  - {type: sphere, center: [0, 0, -36], radius: 1, material: orange}
depth_cue: {front: 10, back: 40, sf: 1, sb: 0, color: [0.6, 0.6, 0.7]}
output: {width: 800, height: 450, encoding: srgb}
