# expect: simulation.duration: '1 fortnight'
simulation:
  duration: 1 fortnight
