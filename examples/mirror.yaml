# Mirror reflection (kr): a mirror sphere between two coloured spheres, over a grey floor.
camera: {eye: [0, 2, 8], look_at: [0, 0.8, 0], up: [0, 1, 0], fov_y: 40}
ambient: 0.3
background: [0.2, 0.25, 0.35]
lights:
  - {type: point, position: [3, 6, 5], intensity: 1}
materials:
  mirror: {ka: 0.02, kd: 0.02, ks: 0.5, n: 100, kr: 0.9}
  red: {ka: 0.3, kd: 0.7, ks: 0.3, n: 30, color: [0.9, 0.2, 0.15]}
  blue: {ka: 0.3, kd: 0.7, ks: 0.3, n: 30, color: [0.2, 0.35, 0.9]}
  floor: {ka: 0.4, kd: 0.6, color: [0.6, 0.6, 0.6]}
objects:
  - {type: sphere, center: [0, 1, 0], radius: 1, material: mirror}
  - {type: sphere, center: [-2.3, 0.6, 0.8], radius: 0.6, material: red}
  - {type: sphere, center: [2.3, 0.6, 0.8], radius: 0.6, material: blue}
  - {type: plane, point: [0, 0, 0], normal: [0, 1, 0], material: floor}
model: {shadows: true, max_depth: 4}
output: {width: 640, height: 360, encoding: srgb}
