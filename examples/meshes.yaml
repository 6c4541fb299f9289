# The three shading modes (docs/model.md §8) for triangle meshes on the same icosphere (80 faces), left to
# right: flat (one evaluation per face, at its centroid), Gouraud (the model at the vertices,
# colours interpolated: the highlight is smeared and faceted) and Phong (normals interpolated,
# the model per pixel). Below: a torus and a cube, procedural meshes, under Phong shading.
camera: {eye: [0, 1.5, 11], look_at: [0, 0.2, 0], up: [0, 1, 0], fov_y: 36}
ambient: 1
background: [0.08, 0.08, 0.1]
lights:
  - {type: point, position: [-4, 9, 16], intensity: 1}
materials:
  clay: {ka: 0.1, kd: 0.6, ks: 0.5, n: 40, color: [0.9, 0.55, 0.3]}
  jade: {ka: 0.1, kd: 0.6, ks: 0.4, n: 60, color: [0.3, 0.75, 0.5]}
  floor: {ka: 0.2, kd: 0.6, color: [0.6, 0.6, 0.65]}
objects:
  - {type: icosphere, subdivisions: 1, center: [-3, 1.3, 0], radius: 1.2, material: clay, shading: flat}
  - {type: icosphere, subdivisions: 1, center: [0, 1.3, 0], radius: 1.2, material: clay, shading: gouraud}
  - {type: icosphere, subdivisions: 1, center: [3, 1.3, 0], radius: 1.2, material: clay, shading: phong}
  - {type: torus, major: 1, minor: 0.35, center: [-1.7, -1.2, 0.5], material: jade, transform: [{rotate: [1, 0, 0, 60]}]}
  - {type: cube, size: 1.4, center: [1.7, -1.2, 0.5], material: jade, transform: [{rotate: [0, 1, 0, 30]}, {rotate: [1, 0, 0, 20]}]}
  - {type: plane, point: [0, -2.2, 0], normal: [0, 1, 0], material: floor}
model: {specular: phong, shadows: true}
output: {width: 960, height: 540, samples: 4}
