# expect: expected acceleration for column 'acceleration', got length
crash:
  acceleration:
    z: [[0 s, 0 g], [0.1 s, 1 m]]
