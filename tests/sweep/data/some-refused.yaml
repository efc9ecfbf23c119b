# Monte Carlo over a duration whose normal spread reaches below zero: those runs are refused by the
# case checks (duration must be > 0) and recorded with their message; the others complete.
name: some-refused
base: ../../../cases/cami-sled.yaml
set:
  occupant.settle_time: 0.05 s
design: monte_carlo
runs: 6
seed: 7
parameters:
  - key: simulation.duration
    normal: {mean: 0.004 s, sd: 0.008 s}
