# expect: 2:13: simulation: expected a map of keys, got '5'
simulation: 5
