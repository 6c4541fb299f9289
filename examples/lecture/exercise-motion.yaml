# SPDX-License-Identifier: Apache-2.0
# The lecture's exercise played as it is told (docs/exercise.md, "The exercise in motion"): the
# geometry of exercise.yaml, the probe `illum eval` solves, rendered. A horizontal surface
# (Ka = Kd = 0.5, Ks = 0, n = 1: the top face y = 0 of a wide box) with the points A = (-3, 0, 0),
# P = (0, 0, 0) and B = (3, 0, 0), each inside a small glowing ring (red A, blue P, green B, the
# colours of their curves in the plot); the point itself, in the ring's middle, is the surface.
# The light moves from PL0 = (-6, 4, 0) to PL1 = (6, 4, 0) while the camera, the viewer, moves
# from PV0 = (6, 4, 0) to PV1 = (-6, 4, 0) at the same speed, always looking at P. Ia = Ip = 1,
# no attenuation. 4 s at 12 fps, 49 frames: frame k, at time k/12 s, is the exercise's sample
# t = k/48 (t = time/4). What to see: the bright spot under the light runs from left to right
# (A at time 1, P at time 2, B at time 3); P is brightest in the middle frame, the light straight
# above it (N.L = 1, I = 0.5 + 0.5 = 1); the viewer's motion changes no shade on the surface
# (Ks = 0), only where the camera sees it from.
#   illum render examples/lecture/exercise-motion.yaml -o exercise-motion.webp
#   illum render examples/lecture/exercise-motion.yaml --time 2 -o middle.png
#   illum explain examples/lecture/exercise-motion.yaml --time 2 --pixel 320,180   # P: I = 1
# The up vector is [0, 0, -1], perpendicular to every view direction of the path (the view is
# straight down at time 2, where [0, 1, 0] would be parallel to it): A stays on the left, B on
# the right, and the horizon, where it shows, stands upright at the side.
animation: {duration: 4, fps: 12}
camera:
  eye: {keys: [[0, [6, 4, 0]], [4, [-6, 4, 0]]], interpolation: linear}   # PV0 -> PV1
  look_at: [0, 0, 0]                                                      # P
  up: [0, 0, -1]
  fov_y: 66
ambient: 1                                                                # Ia
lights:
  - type: point
    intensity: 1                                                          # Ip
    attenuation: none
    position: {keys: [[0, [-6, 4, 0]], [4, [6, 4, 0]]], interpolation: linear}   # PL0 -> PL1
materials:
  surface: {ka: 0.5, kd: 0.5, ks: 0, n: 1}
  # Markers give off their colour and take no light (the plot's #d62728, #1f77b4, #2ca02c).
  mark-a: {ka: 0, kd: 0, ks: 0, emission: [0.839, 0.153, 0.157]}
  mark-p: {ka: 0, kd: 0, ks: 0, emission: [0.122, 0.467, 0.706]}
  mark-b: {ka: 0, kd: 0, ks: 0, emission: [0.173, 0.627, 0.173]}
objects:
  - {type: box, min: [-40, -1, -40], max: [40, 0, 40], material: surface}
  - {type: torus, major: 0.35, minor: 0.05, center: [-3, 0, 0], material: mark-a}   # A
  - {type: torus, major: 0.35, minor: 0.05, center: [0, 0, 0], material: mark-p}    # P
  - {type: torus, major: 0.35, minor: 0.05, center: [3, 0, 0], material: mark-b}    # B
# Linear 8-bit encoding: a pixel of the surface is 255·I, so its grey is the exercise's I (0.5
# far from the light, 1 right under it) and the bright spot stands out.
output: {width: 640, height: 360, samples: 4, encoding: linear}
