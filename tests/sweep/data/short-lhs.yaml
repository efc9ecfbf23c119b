# A small Latin-hypercube sweep for the suite (tests/cli/sweep_cli_test.cpp): the example case cut
# to 20 ms (50 ms settling) so that a run takes a fraction of a second.
name: short-lhs
base: ../../../cases/cami-sled.yaml
set:
  simulation.duration: 0.02 s
  occupant.settle_time: 0.05 s
design: latin_hypercube
runs: 6
seed: 2026
rule: 14cfr25.562
parameters:
  - key: crash.pulse.peak
    uniform: {min: 16 g, max: 26 g}
  - key: restraint.anchors.A3.z
    normal: {mean: 0.70 m, sd: 0.02 m}
  - key: cushions.pan.friction
    lognormal: {median: 0.5, sigma: 0.2}
