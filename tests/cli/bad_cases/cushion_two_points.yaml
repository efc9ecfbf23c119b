# expect: cushions.pan.force_deflection: needs exactly three points
cushions:
  pan:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200]]}
