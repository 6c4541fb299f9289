# "Atenuação Atmosférica: não se confunda com atenuação da iluminação": a row of spheres going
# away from the viewer, lit by a point light near the far end. Light attenuation (f_att) falls
# with the distance from the LIGHT: here the near spheres are the dark ones. Atmospheric
# attenuation (depth cueing, I' = s0·I + (1 − s0)·Idc) blends towards the atmosphere's colour
# with the distance from the VIEWER: the far spheres fade. As the file stands both act; each
# alone:
#   --set lights.0.attenuation=none                 depth cueing alone
#   --set depth_cue.sb=1                            f_att alone (s0 = 1 everywhere: no fading)
camera: {eye: [12, 3, 8], look_at: [0, 0, -15], up: [0, 1, 0], fov_y: 40}
ambient: 0.3
background: [0, 0, 0]
lights:
  - {type: point, position: [12, 4, -36], intensity: 1.6, attenuation: polynomial, kc: 0.3, kl: 0.08, kq: 0.002}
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
output: {width: 480, height: 270, samples: 4, encoding: srgb}
