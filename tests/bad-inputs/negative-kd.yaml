materials:
  m: {kd: -1}
