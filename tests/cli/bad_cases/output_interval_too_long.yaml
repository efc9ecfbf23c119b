# expect: simulation.output_interval: is longer than simulation.duration
simulation: {duration: 0.1 s, output_interval: 0.2 s}
