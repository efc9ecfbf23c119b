# expect: crash.acceleration.x.points: duplicate key
crash:
  acceleration:
    x: {units: [s, g], points: [[0, 0], [1, 1]], points: [[0, 0], [2, 2]]}
