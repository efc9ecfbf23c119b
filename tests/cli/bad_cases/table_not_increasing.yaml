# expect: crash.acceleration.x[2]: 'time' must increase strictly from row to row
crash:
  acceleration:
    x: [[0 s, 0 g], [0.05 s, 10 g], [0.04 s, 0 g]]
