# expect: simulation.limits.max_samples: expected a whole number, got '1.5e6'
simulation: {limits: {max_samples: 1.5e6}}
