# expect: more than simulation.limits.max_samples = 1000
simulation:
  duration: 0.1 s
  limits: {max_samples: 1000}
