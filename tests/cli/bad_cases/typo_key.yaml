# expect: 3:3: simulation.duraton: unknown key (did you mean 'duration'?)
simulation:
  duraton: 0.1 s
