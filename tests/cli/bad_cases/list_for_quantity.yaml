# expect: simulation.duration: expected time
simulation:
  duration: [0.1 s, 0.2 s]
