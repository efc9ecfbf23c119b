# A case built to make the lap belt submarine (issue 5's proof case, not a test of record): the
# cami-sled conditions with everything that favours a lap belt riding up over the pelvis -
# lap anchors far aft and high (a shallow belt angle pulls the belt along the pelvis surface
# instead of pressing it down), a seat back reclined 30 deg (the pelvis rotates rearward under
# the belt), and a slippery pan cushion (the pelvis slides forward under the belt).
# Compare with cases/cami-sled.yaml, where the belt stays below the ASIS line.
name: submarining-demo
description: >-
  Submarining demonstration: cami-sled pulse and occupant with lap anchors far aft and high,
  a 30 deg reclined back and a low-friction pan cushion.
simulation:
  duration: 0.2 s          # covers the pulse (0.1 s) and the occupant's rebound
  output_interval: 0.5 ms
  # The paper used Adams-Moulton; both integrators complete this case. Dormand-Prince takes
  # fewer right-hand sides here (belt sliding at accepted steps favours the one-step method).
  integrator: dormand_prince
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
    # Torso reclined with the back (below); arms, forearms and legs as in cami-sled.
    pelvis_pitch: -30 deg
    chest_pitch: -30 deg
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
  back_angle: 30 deg       # reclined well beyond a typical 10-15 deg
  floor_height: 0.43 m     # assumption: the pan 0.43 m (17 in) above the floor puts the heels on it
cushions:
  # "lightly padded" (paper): the data.md 5.2 default 75 mm foam in the three-point form,
  # an engineering estimate [D].
  pan:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.1          # slippery cover: the pelvis slides forward under the belt
  back:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5
restraint:
  type: lap_diagonal_left  # "lap belt and diagonal shoulder belt" (paper); assumption: over the left shoulder
  anchors:
    # Far aft and high: 0.25 m behind the seat reference point, 0.30 m above the pan.
    A1: [-0.25 m, 0.25 m, 0.30 m]
    A2: [-0.25 m, -0.25 m, 0.30 m]
    # Assumption: shoulder belt anchor behind and above the left shoulder.
    A3: [-0.20 m, 0.20 m, 0.70 m]
  webbing:
    # data.md 5.1 [R]/[D]: polyester, about 8 % elongation at 11.1 kN.
    force_strain: {units: ['%', N], points: [[2, 2780], [4, 5560], [8, 11120]]}
    friction: 0.3          # as cami-sled
  slack: 0 m               # assumption: belts snug, as in a sled test set-up
