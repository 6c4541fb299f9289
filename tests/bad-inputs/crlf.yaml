camera: {eye: [0, 0, 20]}
materials:
  m: {kd: -2}
