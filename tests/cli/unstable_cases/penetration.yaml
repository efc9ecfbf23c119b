# expect: into plane 'floor', deeper than its own size
# Pan and floor that carry 3 N at most under ten times Earth's gravity: the feet sink through the
# floor, deeper than the foot surface is long, by t = 0.08 s.
simulation: {duration: 0.3 s, integrator: dormand_prince}
crash: {gravity: 100 m/s^2}
occupant: {settle_time: 0 s}
cushions:
  pan: {force_deflection: {units: [mm, N], points: [[1, 1], [2, 2], [3, 3]]}}
  floor: {force_deflection: {units: [mm, N], points: [[1, 1], [2, 2], [3, 3]]}}
