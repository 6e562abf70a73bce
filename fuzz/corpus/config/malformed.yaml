gabor: [1, 2
