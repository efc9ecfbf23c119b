# expect: simulation.outputs.positions: expected true or false, got 'maybe'
simulation:
  outputs: {positions: maybe}
