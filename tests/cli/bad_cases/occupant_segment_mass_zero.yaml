# expect: occupant.segments.forearm_r.mass: must be greater than zero, got 0 kg
occupant:
  segments:
    forearm_r: {mass: 0 kg}
