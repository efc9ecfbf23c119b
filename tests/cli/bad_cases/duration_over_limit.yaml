# expect: simulation.duration: 20 s is longer than simulation.limits.max_duration = 10 s
simulation: {duration: 20 s}
