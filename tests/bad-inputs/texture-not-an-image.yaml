materials:
  wood: {map_kd: texture-not-an-image.yaml}
