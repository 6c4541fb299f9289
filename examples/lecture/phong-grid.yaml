# The lecture's figure: "Iluminação pelo modelo de Phong para diferentes valores de ks e n.
# Ia = Ip = 1.0, ka = 0.1, kd = 0.45. Da esquerda para a direita, n = 3, 5, 10, 27, 200.
# De cima para baixo ks = 0.1, 0.25, 0.5."  This is also scene S1 of the benchmarks and the
# scene `illum render` renders when given none.
camera: {eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 23.141}   # 40° across at 16:9
ambient: 1.0
background: [0, 0, 0]
lights:
  - {type: point, position: [-10, 10, 15], intensity: 1.0, attenuation: none}
materials:
  n3-ks010: {ka: 0.1, kd: 0.45, ks: 0.1, n: 3}
  n5-ks010: {ka: 0.1, kd: 0.45, ks: 0.1, n: 5}
  n10-ks010: {ka: 0.1, kd: 0.45, ks: 0.1, n: 10}
  n27-ks010: {ka: 0.1, kd: 0.45, ks: 0.1, n: 27}
  n200-ks010: {ka: 0.1, kd: 0.45, ks: 0.1, n: 200}
  n3-ks025: {ka: 0.1, kd: 0.45, ks: 0.25, n: 3}
  n5-ks025: {ka: 0.1, kd: 0.45, ks: 0.25, n: 5}
  n10-ks025: {ka: 0.1, kd: 0.45, ks: 0.25, n: 10}
  n27-ks025: {ka: 0.1, kd: 0.45, ks: 0.25, n: 27}
  n200-ks025: {ka: 0.1, kd: 0.45, ks: 0.25, n: 200}
  n3-ks050: {ka: 0.1, kd: 0.45, ks: 0.5, n: 3}
  n5-ks050: {ka: 0.1, kd: 0.45, ks: 0.5, n: 5}
  n10-ks050: {ka: 0.1, kd: 0.45, ks: 0.5, n: 10}
  n27-ks050: {ka: 0.1, kd: 0.45, ks: 0.5, n: 27}
  n200-ks050: {ka: 0.1, kd: 0.45, ks: 0.5, n: 200}
objects:
  - {type: sphere, center: [-5, 2.5, 0], radius: 1, material: n3-ks010}
  - {type: sphere, center: [-2.5, 2.5, 0], radius: 1, material: n5-ks010}
  - {type: sphere, center: [0, 2.5, 0], radius: 1, material: n10-ks010}
  - {type: sphere, center: [2.5, 2.5, 0], radius: 1, material: n27-ks010}
  - {type: sphere, center: [5, 2.5, 0], radius: 1, material: n200-ks010}
  - {type: sphere, center: [-5, 0, 0], radius: 1, material: n3-ks025}
  - {type: sphere, center: [-2.5, 0, 0], radius: 1, material: n5-ks025}
  - {type: sphere, center: [0, 0, 0], radius: 1, material: n10-ks025}
  - {type: sphere, center: [2.5, 0, 0], radius: 1, material: n27-ks025}
  - {type: sphere, center: [5, 0, 0], radius: 1, material: n200-ks025}
  - {type: sphere, center: [-5, -2.5, 0], radius: 1, material: n3-ks050}
  - {type: sphere, center: [-2.5, -2.5, 0], radius: 1, material: n5-ks050}
  - {type: sphere, center: [0, -2.5, 0], radius: 1, material: n10-ks050}
  - {type: sphere, center: [2.5, -2.5, 0], radius: 1, material: n27-ks050}
  - {type: sphere, center: [5, -2.5, 0], radius: 1, material: n200-ks050}
model: {specular: phong, viewer: local, shadows: false}
output: {width: 1920, height: 1080, samples: 1, encoding: linear}
