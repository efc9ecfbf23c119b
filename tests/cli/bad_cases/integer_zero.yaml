# expect: simulation.limits.max_samples: must be at least 1
simulation: {limits: {max_samples: 0}}
