# expect: restraint.preload: give slack or preload, not both
restraint:
  type: lap
  anchors:
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
  slack: 10 mm
  preload: 100 N
