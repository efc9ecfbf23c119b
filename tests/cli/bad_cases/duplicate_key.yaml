# expect: 4:3: simulation.duration: duplicate key
simulation:
  duration: 0.1 s
  duration: 0.2 s
