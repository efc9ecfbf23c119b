# expect: segment pelvis turns at
# A stiff pan (10 MN at 0.03 mm) with the error control all but switched off (relative 0.9,
# absolute 1e6): explicit Dormand-Prince at 1 ms steps is far outside its stability region for
# the pan's contact frequency, so the pelvis is thrown off, spinning at thousands of rad/s, within a few steps.
simulation:
  duration: 0.1 s
  integrator: dormand_prince
  time_step: {initial: 1 ms, min: 0.1 ms, max: 2 ms}
  tolerance: {relative: 0.9, absolute: 1e6}
crash: {pulse: {shape: half_sine, peak: 21 g, duration: 0.1 s}}
occupant: {settle_time: 0 s}
cushions:
  pan: {force_deflection: {units: [mm, N], points: [[0.01, 1e5], [0.02, 1e6], [0.03, 1e7]]}}
