materials:
  veil: {opacity: 2}
