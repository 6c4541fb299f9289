points: [{name: P, position: [0, 0, 0]}]
normal: [0, 1, 0]
material: {ka: 0.1, kd: [0.5, 0.4, 0.3], ks: 0.5, n: 50, color: [1, 0.5, 0.2]}
ambient: [0.2, 0.2, 0.2]
lights:
  - {type: spot, position: [0, 5, 0], direction: [0, -1, 0], cutoff: 30, exponent: 8, intensity: 1}
  - {type: directional, direction: [-1, -1, 0], intensity: 0.5}
  - {type: point, position: [2, 2, 2], attenuation: polynomial, kc: 1, kl: 0.1, kq: 0.01}
viewer: {position: [0, 3, 3]}
model: {specular: blinn}
