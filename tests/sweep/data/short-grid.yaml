# A small sweep for the suite: the example case cut to 20 ms (50 ms settling) so that a run takes
# a fraction of a second; two parameters on a 2 x 2 grid.
name: short-grid
base: ../../../cases/cami-sled.yaml
set:
  simulation.duration: 0.02 s
  occupant.settle_time: 0.05 s
design: grid
rule: 14cfr25.562
parameters:
  - key: crash.pulse.peak
    values: [16 g, 24 g]
  - key: restraint.anchors.A1.x
    range: {from: -0.08 m, to: -0.02 m, steps: 2}
