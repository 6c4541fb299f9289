# "Em rigor, dever-se-ia usar uma função W(θ) em vez de Ks": a polished floor seen at a low
# angle, lit by a light low and far behind it, so that the highlight on the floor is at grazing
# incidence: where it shines (z ≈ −8.3, the mirror point between the light and the eye)
# cos θ = N·L ≈ 0.09. With the constant Ks = 0.1 the highlight is faint; with
# specular_weight: schlick, W(θ) = Ks + (1 − Ks)(1 − cos θ)^5 ≈ 0.1 + 0.9·0.91^5 ≈ 0.66 there,
# six times brighter, as real surfaces shine at grazing angles (a road against a low sun):
#   --set materials.floor.specular_weight=schlick
camera: {eye: [0, 1.5, 8], look_at: [0, 0.2, -10], up: [0, 1, 0], fov_y: 40}
ambient: 1.0
background: [0.02, 0.02, 0.04]
lights:
  - {type: point, position: [0, 2, -30], intensity: 1.0}
materials:
  floor: {ka: 0.1, kd: 0.45, ks: 0.1, n: 20, color: [0.55, 0.6, 0.7], specular_weight: constant}
objects:
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
output: {width: 320, height: 200, samples: 4, encoding: srgb}
