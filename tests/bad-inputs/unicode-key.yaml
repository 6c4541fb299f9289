câmera: {eye: [0, 0, 20]}
