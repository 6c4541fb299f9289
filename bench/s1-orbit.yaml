# SPDX-License-Identifier: Apache-2.0
# Benchmark scene S1-orbit (bench/README.md): S1, the lecture's sphere grid, with its light
# orbiting the grid once in 5 s at 24 fps: 120 frames (loop: the frame at 5 s is the first).
animation: {duration: 5, fps: 24, loop: true}
camera: {eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 23.141}   # 40° across at 16:9
ambient: 1.0
background: [0, 0, 0]
lights:
  - type: point
    intensity: 1.0
    attenuation: none
    position: {interpolation: smooth,
               keys: [[0, [14.0000, 0.0000, 15]],
                      [0.3125, [12.9343, 5.3576, 15]],
                      [0.625, [9.8995, 9.8995, 15]],
                      [0.9375, [5.3576, 12.9343, 15]],
                      [1.25, [0.0000, 14.0000, 15]],
                      [1.5625, [-5.3576, 12.9343, 15]],
                      [1.875, [-9.8995, 9.8995, 15]],
                      [2.1875, [-12.9343, 5.3576, 15]],
                      [2.5, [-14.0000, 0.0000, 15]],
                      [2.8125, [-12.9343, -5.3576, 15]],
                      [3.125, [-9.8995, -9.8995, 15]],
                      [3.4375, [-5.3576, -12.9343, 15]],
                      [3.75, [-0.0000, -14.0000, 15]],
                      [4.0625, [5.3576, -12.9343, 15]],
                      [4.375, [9.8995, -9.8995, 15]],
                      [4.6875, [12.9343, -5.3576, 15]],
                      [5, [14.0000, -0.0000, 15]]]}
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
