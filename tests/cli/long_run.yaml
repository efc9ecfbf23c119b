# A run long enough (5 s simulated) to be interrupted by tests/cli/hardening_test.cpp; no settling,
# so the signal lands in the crash phase, after the t = 0 row.
name: long_run
simulation: {duration: 5 s, output_interval: 10 ms, integrator: dormand_prince}
crash: {pulse: {shape: half_sine, peak: 10 g, duration: 0.1 s}}
occupant: {settle_time: 0 s}
