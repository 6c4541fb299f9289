animation: {duration: 2, fps: 0}
