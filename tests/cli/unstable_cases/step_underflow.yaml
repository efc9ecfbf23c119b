# expect: step underflow at t =
# The same stiff pan with the step held between 0.5 ms and 1 ms: the error test needs a far smaller
# step at the first contact and may not take one.
simulation:
  duration: 0.1 s
  integrator: dormand_prince
  time_step: {initial: 0.5 ms, min: 0.5 ms, max: 1 ms}
crash: {pulse: {shape: half_sine, peak: 21 g, duration: 0.1 s}}
occupant: {settle_time: 0 s}
cushions:
  pan: {force_deflection: {units: [mm, N], points: [[0.01, 1e5], [0.02, 1e6], [0.03, 1e7]]}}
