# "Para faces planas, pode considerar-se que a fonte de luz e o observador estão suficientemente
# afastados: V, N e L constantes sobre toda a superfície": a faceted icosphere and a floor. With
# a directional light, an infinite viewer and flat shading, N, L and V are the same all over a
# face, so each face has one colour: one evaluation per face is exact. With the point light and
# local viewer of this file, L and V change across every face: the floor shades from near to
# far, and Phong shading's interpolated normals round the icosphere and show its highlight:
#   --set 'lights.0={type: directional, direction: [0.4, -0.8, -0.6]}' \
#   --set model.viewer=infinite --set model.shading=flat
camera: {eye: [0, 3, 7], look_at: [0, 0.3, 0], up: [0, 1, 0], fov_y: 40}
ambient: 0.4
background: [0.05, 0.05, 0.08]
lights:
  - {type: point, position: [-2, 4, 3], intensity: 1.0}
materials:
  plastic: {ka: 0.15, kd: 0.6, ks: 0.5, n: 30, color: [0.3, 0.55, 0.9]}
  floor: {ka: 0.2, kd: 0.7, ks: 0.3, n: 10, color: [0.85, 0.85, 0.8]}
objects:
  - {type: icosphere, subdivisions: 1, center: [0, 1, 0], radius: 1, material: plastic}
  - {type: box, min: [-3, -0.1, -3], max: [3, 0, 3], material: floor}
model: {specular: phong, viewer: local, shading: phong}
output: {width: 360, height: 270, samples: 4, encoding: srgb}
