# expect: restraint.anchors.A2: is required for restraint.type lap
restraint:
  type: lap
  anchors:
    A1: [-0.05 m, 0.25 m, 0.08 m]
