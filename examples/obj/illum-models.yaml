# The MTL illumination models side by side, from one OBJ file (illum-models.obj/.mtl):
# illum 1 (matte), 2 (plastic, Blinn highlight), 3 (mirror), 4 (window glass, no bending)
# and 7 (glass: refraction with Fresnel), over a textured checker floor (map_Kd).
# The materials come from the MTL; this file only places the camera and the lights.
camera: {eye: [0, 3.6, 13], look_at: [0, 0.9, 0], up: [0, 1, 0], fov_y: 34}
ambient: 1
background: [0.25, 0.3, 0.4]
lights:
  - {type: point, position: [-5, 9, 7], intensity: 0.8}
  - {type: point, position: [6, 5, 9], intensity: 0.3}
objects:
  - {type: mesh, file: illum-models.obj}
model: {specular: blinn, shadows: true, max_depth: 6}
output: {width: 960, height: 540, samples: 4}
