# expect: restraint.anchors.A3: is required for restraint.type lap_diagonal_left
restraint:
  type: lap_diagonal_left
  anchors:
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
