# expect: 3:13: simulation.duration: must be greater than zero
simulation:
  duration: -0.2 s
