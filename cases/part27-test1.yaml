# 14 CFR 27.562(b)(1), test 1: a normal-category rotorcraft seat, a downward velocity change of
# at least 30 ft/s, 30 g reached within 0.031 s, the longitudinal axis canted up 60 deg to the
# impact vector (criteria.md 5.1 [V]). The pulse is the ideal triangle of the built-in test.
# Values the regulation does not give are marked "assumption" with their reasoning.
name: part27-test1
description: >-
  14 CFR 27.562 test 1: Hybrid II 50th, rigid seat, lap + diagonal belt, ideal
  30 g / 30 ft/s triangle, impact vector 60 deg below the longitudinal axis.
simulation:
  duration: 0.15 s         # the ideal pulse lasts 2 dV / G = 0.062 s; ~0.09 s more for the rebound
  output_interval: 0.5 ms
  # Dormand-Prince as cami-sled (Adams-Moulton stops with a step underflow when the shoulder
  # belt slides, README "Known limits").
  integrator: dormand_prince
  # With the default 1 ns smallest step this case stops with a step underflow when the pelvis
  # bottoms the pan cushion and the belts slide (a non-smooth right-hand side); 1 ps lets the
  # step control pass through it.
  time_step: {min: 1e-12 s}
crash:
  # The built-in test (src/crash/standard_tests.cpp): the ideal triangle along an impact vector
  # 60 deg below the longitudinal axis, the aircraft pitched 30 deg nose down so the velocity
  # change is vertical, downward; the aircraft starts with the pulse's velocity change.
  standard: 14cfr27.562-test1
occupant:
  # 27.562(b): ATD per 49 CFR Part 572 Subpart B, 170 lb (criteria.md 5 [V]).
  type: hybrid2_50th
  position:
    # Assumption, as cami-sled: upright seated posture against a back reclined 10 deg; arms along
    # the torso, forearms on the thighs, lower legs vertical ("normal upright" posture of the
    # regulation's paragraph (b)).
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
  # Assumption: a lap belt and a diagonal shoulder belt over the left shoulder, the cami-sled
  # restraint. A crew seat would have a double shoulder harness (restraint.type
  # lap_double_harness); with it this case currently takes about 50 s (60,000 steps: the step
  # control labours through the sliding straps, README "Known limits"), so the diagonal belt is
  # used until that is solved.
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
  rule: 14cfr27.562         # the regulation this test is run for: pass/fail in the summary and report
