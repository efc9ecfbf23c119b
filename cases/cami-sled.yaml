# The paper's validation series (Laananen, "Mathematical Simulation for Crashworthy Aircraft Seat
# Design", Results): ten identical CAMI sled tests, a 50th-percentile dummy in a lightly padded
# rigid seat, lap belt and diagonal shoulder belt, 13.4 m/s, longitudinal half-sine of about 21 g
# and 0.1 s. Values not given by the paper are marked "assumption" with their reasoning.
name: cami-sled
description: >-
  CAMI sled series of the paper: 50th dummy, rigid seat, lap + diagonal belt, 13.4 m/s,
  21 g / 0.1 s longitudinal half-sine.
simulation:
  duration: 0.2 s          # covers the pulse (0.1 s) and the occupant's rebound
  output_interval: 0.5 ms
  # The paper's Adams-Moulton (the program's default). On this case it is the better of the two:
  # tightening its tolerance tenfold moves every peak by at most 0.6 % (femur left 5 %) over 10
  # round-off-perturbed runs, against 1.1 % (lumbar tension) for Dormand-Prince, with ~23 % fewer
  # evaluations (docs/validation.md "Numerical convergence", session 14; docs/performance.md).
  integrator: adams_moulton
crash:
  pulse:
    shape: half_sine       # "approximately a half-sine wave" (paper)
    peak: 21 g             # paper
    duration: 0.1 s        # paper
    direction: {azimuth: 0 deg, elevation: 0 deg}   # longitudinal (paper)
  # The paper's 13.4 m/s impact speed; 21 g / 0.1 s removes 2AT/pi = 13.1 m/s of it (the two are
  # consistent to 2 %, data.md 6.1), so the sled is left moving at 0.3 m/s.
  initial_velocity: {x: 13.4 m/s, y: 0, z: 0}
occupant:
  type: hybrid2_50th       # "50th percentile dummy" (paper); Part 572 Subpart B
  position:
    # Assumption: upright seated posture against a back reclined 10 deg (below); arms along the
    # torso, forearms on the thighs, lower legs vertical (the paper's reference position).
    pelvis_pitch: -10 deg
    chest_pitch: -10 deg
    head_pitch: 0 deg
    upper_arm_pitch: -10 deg
    forearm_pitch: 10 deg
    thigh_pitch: 0 deg
    leg_pitch: 0 deg
  settle_time: 0.2 s
seat:
  type: rigid              # "rigid seat" (paper)
  reference_point: [0, 0, 0]
  pan_angle: 0 deg         # assumption: flat sled seat pan
  back_angle: 10 deg       # assumption: a typical aircraft seat-back recline (10-15 deg)
  floor_height: 0.43 m     # assumption: the pan 0.43 m (17 in) above the floor puts the heels on it
cushions:
  # "lightly padded" (paper): the data.md 5.2 default 75 mm foam in the three-point form,
  # an engineering estimate [D].
  pan:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5          # assumption: dummy clothing on a fabric cover
  back:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5
restraint:
  type: lap_diagonal_left  # "lap belt and diagonal shoulder belt" (paper); assumption: over the left shoulder
  anchors:
    # Assumption: lap anchors 0.5 m apart, 50 mm behind the seat reference point and 80 mm above
    # the pan, near the H-point height (86 mm above the pan, data.md 1.4 [V2]).
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
    # Assumption: shoulder belt anchor behind and above the left shoulder.
    A3: [-0.20 m, 0.20 m, 0.70 m]
  webbing:
    # data.md 5.1 [R]/[D]: polyester, about 8 % elongation at 11.1 kN.
    force_strain: {units: ['%', N], points: [[2, 2780], [4, 5560], [8, 11120]]}
    friction: 0.3          # assumption: webbing on the dummy's clothing
  slack: 0 m               # assumption: belts snug, as in a sled test set-up
injury:
  # The paper's light-aircraft setting: the CAMI series predates 14 CFR 23.562, whose occupant
  # limits are applied here for orientation only.
  rule: 14cfr23.562
