# 14 CFR 25.562(b)(2), test 2: a forward-facing transport-category passenger seat, forward
# velocity change of at least 44 ft/s, at least 16 g reached within 0.09 s, the airplane's
# longitudinal axis yawed 10 deg, wings level (criteria.md 5.1 [V]). The pulse is the ideal
# triangle of the built-in test (crash.standard, src/crash/standard_tests.cpp). Values the
# regulation does not give are marked "assumption" with their reasoning. Not modelled: the
# floor-rail misalignment preload of 25.562(b)(2) (10 deg pitch, 10 deg roll) - it acts on a
# deformable seat structure, and this case's seat is rigid.
name: part25-test2
description: >-
  14 CFR 25.562 test 2: Hybrid II 50th, rigid seat, lap + diagonal belt, ideal 16 g / 44 ft/s
  triangle, 10 deg yaw to the right.
simulation:
  duration: 0.25 s         # the ideal pulse lasts 2 dV / G = 0.171 s; 80 ms more for the rebound
  output_interval: 0.5 ms
  # Dormand-Prince as cami-sled (Adams-Moulton stops with a step underflow when the shoulder
  # belt slides, README "Known limits").
  integrator: dormand_prince
crash:
  standard: 14cfr25.562-test2
  # The regulation takes the yaw side worse for the torso strap slipping off the shoulder
  # (25.562(b)(2)). The strap crosses the left shoulder (restraint below); an impact vector 10 deg
  # to the right throws the torso forward and to the right, away from the strap's shoulder, the
  # side on which it can slip off (reasoning; no test data).
  standard_yaw: right
occupant:
  # 25.562(b): "170-pound anthropomorphic test dummy, as defined by 49 CFR Part 572, Subpart B"
  # (criteria.md 5 [V]).
  type: hybrid2_50th
  position:
    # Assumption, as cami-sled: upright seated posture against a back reclined 10 deg; arms along
    # the torso, forearms on the thighs, lower legs vertical ("seated in the normal upright
    # position", 25.562(b)).
    pelvis_pitch: -10 deg
    chest_pitch: -10 deg
    head_pitch: 0 deg
    upper_arm_pitch: -10 deg
    forearm_pitch: 10 deg
    thigh_pitch: 0 deg
    leg_pitch: 0 deg
  settle_time: 0.2 s
seat:
  type: rigid              # the only seat model built; a certification seat deforms (not modelled)
  reference_point: [0, 0, 0]
  pan_angle: 0 deg         # assumption: flat pan, as cami-sled
  back_angle: 10 deg       # assumption: a typical aircraft seat-back recline (10-15 deg)
  floor_height: 0.43 m     # assumption: pan 0.43 m (17 in) above the floor puts the heels on it
cushions:
  # Assumption: the data.md 5.2 default 75 mm foam in the three-point form, an engineering
  # estimate [D], as cami-sled.
  pan:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5          # assumption: dummy clothing on a fabric cover
  back:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5
restraint:
  # Assumption: a three-point (lap + diagonal) belt over the left shoulder, the restraint of the
  # cami-sled case, so that test 2's torso-strap criteria (single strap <= 1,750 lbf, strap stays
  # on the shoulder, criteria.md 4.3) are exercised. Many passenger seats have a lap belt only.
  type: lap_diagonal_left
  anchors:
    # Assumption, as cami-sled: lap anchors 0.5 m apart, 50 mm behind the seat reference point
    # and 80 mm above the pan, near the H-point height (86 mm above the pan, data.md 1.4 [V2]).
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
  rule: 14cfr25.562         # the regulation this test is run for: pass/fail in the summary and report
