# expect: crash.acceleration.y: a table needs at least two points
crash:
  acceleration:
    y: [[0 s, 0 g]]
