# The lecture's case for f_att: "se a projecção de duas faces paralelas com as mesmas
# características físicas aparecessem sobrepostas, o observador não conseguiria distinguir
# entre o fim de uma e o início da outra". Two parallel faces of one material, 5 units apart,
# overlapping on screen, lit from near the eye. With f_att they differ (the far face is
# darker); render with --set lights.0.attenuation=none and they merge into one shape.
camera: {eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 30}
ambient: 0.0
background: [0.1, 0.1, 0.15]
lights:
  - {type: point, position: [0, 0, 30], intensity: 1.0, attenuation: polynomial, kc: 0, kl: 0, kq: 0.0011}
materials:
  panel: {ka: 0, kd: 0.8, color: [0.8, 0.8, 0.8]}
objects:
  - {type: box, min: [-3, -2, -0.05], max: [1, 2, 0.05], material: panel}
  - {type: box, min: [-1, -3, -5.05], max: [4, 1.5, -4.95], material: panel}
output: {width: 640, height: 480, encoding: srgb}
