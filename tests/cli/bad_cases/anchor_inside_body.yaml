# expect: restraint.anchors.A1: the anchor (0.120, 0.000, 0.120) m lies inside the occupant's
restraint:
  type: lap
  anchors:
    A1: [0.12 m, 0 m, 0.12 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
