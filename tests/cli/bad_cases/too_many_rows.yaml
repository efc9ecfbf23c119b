# expect: simulation.output_interval: channels.csv would hold
simulation: {duration: 10 s, output_interval: 1 us}
