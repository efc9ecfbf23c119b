# expect: forces must be >= 0 and non-decreasing
cushions:
  back:
    force_deflection: {units: [mm, N], points: [[10, 2000], [50, 1200], [65, 10000]]}
