# expect: restraint.webbing.force_strain: forces must be >= 0 and must not decrease
restraint:
  type: lap
  anchors:
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
  webbing:
    force_strain: {units: ['%', N], points: [[2, 6000], [4, 5000], [8, 11000]]}
