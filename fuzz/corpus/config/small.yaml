feature_maps:
  centers: [2, 3]
  deltas: [3]
  map_level: 3
weights: {intensity: 1, color: 0, orientation: 2}
