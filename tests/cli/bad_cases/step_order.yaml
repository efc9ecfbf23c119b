# expect: simulation.time_step.initial: must not be larger than time_step.max
simulation: {time_step: {initial: 1 ms, max: 0.1 ms}}
