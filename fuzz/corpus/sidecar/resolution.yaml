resolution: 0.05
