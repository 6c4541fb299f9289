# The lecture's argument against 1/d² ("O factor 1/dl² não funcionaria bem. Para fontes de luz
# muito distantes este factor não varia suficientemente. Se a fonte estiver próxima, resultam
# variações muito acentuadas entre objectos semelhantes."): three identical spheres 3 apart in a
# row, lit along the row by a point light under f_att = 1/d². Near (the light at (−2, 2, 2)):
# d = 2.46, 4.75, 7.49 to the nearest points, f_att relative to the first 1, 0.27, 0.11: each
# sphere several times darker than the one before. Far (--set 'lights.0.position=[-40, 2, 2]'):
# d = 39.1, 42.1, 45.1, relative f_att 1, 0.86, 0.75: the distance hardly shows. Ip is chosen
# per light so that the first sphere's nearest point gets f_att·Ip = 1 (Ip = d²: 6.07 near,
# 1529 far):
#   illum grid examples/lecture/near-far-light.yaml \
#     --rows 'lights.0.position=[-2, 2, 2],[-40, 2, 2]' --rows lights.0.intensity=6.07,1529 -o nf.png
camera: {eye: [3, 4, 9], look_at: [3, 0, 0], up: [0, 1, 0], fov_y: 35}
ambient: 0.3
background: [0, 0, 0]
lights:
  - {type: point, position: [-2, 2, 2], intensity: 6.07, attenuation: quadratic}
materials:
  matte: {ka: 0.1, kd: 0.9, ks: 0, n: 1, color: [0.9, 0.85, 0.7]}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: matte}
  - {type: sphere, center: [3, 0, 0], radius: 1, material: matte}
  - {type: sphere, center: [6, 0, 0], radius: 1, material: matte}
output: {width: 480, height: 240, samples: 4, encoding: srgb}
