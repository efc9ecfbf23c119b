# expect: occupant.segments.head.inertia: segment head would have principal inertias (0.01, 0.01, 0.05) kg m^2; each must be > 0 and at most the sum of the other two
occupant:
  segments:
    head: {inertia: [0.01 kg*m^2, 0.01 kg*m^2, 0.05 kg*m^2]}
