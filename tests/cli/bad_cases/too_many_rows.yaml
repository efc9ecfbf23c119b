# expect: simulation.output_interval: would write
simulation: {duration: 10 s, output_interval: 1 us}
