# One cell of the lecture's sphere grid: one sphere (Ia = Ip = 1.0, ka = 0.1, kd = 0.45) lit as
# the grid's spheres are, framed alone, for `illum grid` to vary ks and n over it:
#   illum grid examples/lecture/phong-grid/sphere.yaml \
#       --rows materials.sphere.ks=0.1,0.25,0.5 --cols materials.sphere.n=3,5,10,27,200 -o grid.png
# (examples/lecture/phong-grid/make.sh, with the lecture's caption). The unlabelled grid of
# fifteen spheres in one image stays ../phong-grid.yaml, which `illum render` renders by default.
camera: {eye: [0, 0, 20], look_at: [0, 0, 0], up: [0, 1, 0], fov_y: 7.2}
ambient: 1.0
background: [0, 0, 0]
lights:
  - {type: point, position: [-10, 10, 15], intensity: 1.0, attenuation: none}
materials:
  sphere: {ka: 0.1, kd: 0.45, ks: 0.5, n: 27}
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: sphere}
model: {specular: phong, viewer: local, shadows: false}
output: {width: 240, height: 240, samples: 4, encoding: linear}
