# expect: simulation.time_step.max: must be at least twice time_step.min
simulation: {time_step: {initial: 1 ms, min: 1 ms, max: 1.5 ms}}
