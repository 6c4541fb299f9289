materials:
  glass: {kt: 0.9, ior: 0}
