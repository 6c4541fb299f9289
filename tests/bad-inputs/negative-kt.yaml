materials:
  glass: {kt: -0.5}
