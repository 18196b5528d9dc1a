origin: [0, 0]
bogus: 1
