# expect: 3:13: simulation.duration: '21 g': expected time
simulation:
  duration: 21 g
