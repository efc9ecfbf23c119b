# A trade study around the CAMI sled case (cases/cami-sled.yaml): 200 Latin-hypercube runs over
# five parameters, pass/fail by 14 CFR 25.562. Run it with
#   seatsim sweep cases/cami-sled-sweep.yaml -j 2            (threads)
#   mpirun -np 5 seatsim sweep cases/cami-sled-sweep.yaml --mpi   (rank 0 hands out, 4 workers)
# The spreads below are assumptions (the paper gives no scatter of its ten tests), each with its
# reasoning; every run is the base case with these five values written in.
name: cami-sled-sweep
description: >-
  CAMI sled case, 200-run Latin hypercube: pulse peak, shoulder anchor x and z, occupant mass,
  pan friction; 14 CFR 25.562 limits.
base: cami-sled.yaml
design: latin_hypercube
runs: 200
seed: 2026
rule: 14cfr25.562
parameters:
  # Pulse scatter between nominally identical sled tests. Assumption: +-2 g about the paper's 21 g,
  # the width of the acceptance band drawn about 2 g below the ideal pulse in AC 25.562-1B /
  # AS8049 (criteria.md 5.2 [R]), taken as the test-to-test spread.
  - key: crash.pulse.peak
    uniform: {min: 19 g, max: 23 g}
  # Belt anchor position, the designer's variable: the diagonal belt's upper anchor +-50 mm fore-aft
  # and in height about the base case's assumed (-0.20 m, 0.70 m).
  - key: restraint.anchors.A3.x
    uniform: {min: -0.25 m, max: -0.15 m}
  - key: restraint.anchors.A3.z
    uniform: {min: 0.65 m, max: 0.75 m}
  # Occupant size by mass: from the Hybrid III 5th-percentile female, 49.0 kg (data.md 1.2 [V],
  # NHTSA), to the Hybrid III 50th male, 78.15 kg (data.md 1.1 [V]). The 95th male is not in the
  # reference data, so it is not reached; stature stays the dummy's own.
  - key: occupant.mass
    uniform: {min: 49.0 kg, max: 78.15 kg}
  # Pan cushion friction: the base case assumes 0.5 for dummy clothing on fabric; assumption: a
  # lognormal scatter of sigma 0.2 (95 % of runs within 0.34 .. 0.74), positive by construction.
  - key: cushions.pan.friction
    lognormal: {median: 0.5, sigma: 0.2}
