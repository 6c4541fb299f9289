materials:
  wood: {map_kd: missing.png}
